// Peer for bench_delaunay: CGAL's Delaunay_triangulation_3 (range constructor: spatial sort, then
// insertion; exact predicates, inexact constructions kernel) on N uniform random points in the
// unit cube. Built and run by examples/bench_delaunay_peers.py when g++ and CGAL's headers
// (Debian: libcgal-dev) are present. Prints one JSON line like bench_delaunay.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Delaunay_triangulation_3<K> Triangulation;

int main(int argc, char** argv) {
    std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<K::Point_3> points;
    points.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        double x = unit(rng), y = unit(rng), z = unit(rng);
        points.emplace_back(x, y, z);
    }
    auto start = std::chrono::steady_clock::now();
    Triangulation dt(points.begin(), points.end());
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("{\"points\":%zu,\"seconds\":%.4f,\"points_per_s\":%.0f,\"finite_tetrahedra\":%zu,"
                "\"valid\":%s}\n",
                n, seconds, n / seconds, dt.number_of_finite_cells(), dt.is_valid() ? "true" : "false");
    return 0;
}
