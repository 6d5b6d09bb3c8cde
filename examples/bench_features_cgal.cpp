// Peer for bench_remesh_peers.py (tool `cgal_features`): CGAL Mesh_3 with feature protection on a
// closed polyhedral surface. Polyhedral_mesh_domain_with_features_3, detect_features(ANGLE), then
// make_mesh_3 with facet_angle 25, facet_size S, facet_distance 0.1 S, edge_size E (the spacing of
// the protecting balls along the detected feature polylines), no cell criteria, no_perturb,
// no_exude: the same surface criteria as the script's `cgal` tool plus the features. Built by the
// benchmark only (g++ -O3 against Debian's libcgal-dev; sequential, no TBB), never by `npm test`.
//
// usage: bench_features_cgal IN.off S OUT.obj [ANGLE=60] [E=S]
//
// Writes the surface facets of the complex (each once, oriented with the inside on its negative
// side) as OBJ, over the vertices they use, and prints one JSON line: "core" the wall seconds and
// "cpu" the process CPU seconds of detect_features + make_mesh_3 (file I/O and the domain's
// AABB tree excluded, as the other tools are timed), plus the corners and feature edges
// (1-dimensional complex) of the output.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/make_mesh_3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Mesh_polyhedron_3<K>::type Polyhedron;
typedef CGAL::Polyhedral_mesh_domain_with_features_3<K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain, CGAL::Default, CGAL::Sequential_tag>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr, Mesh_domain::Corner_index,
                                                Mesh_domain::Curve_index>
    C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;
namespace params = CGAL::parameters;

static double cpu_seconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: bench_features_cgal IN.off S OUT.obj [ANGLE=60] [E=S]\n");
        return 2;
    }
    const double size = std::atof(argv[2]);
    const double angle = argc > 4 ? std::atof(argv[4]) : 60.0;
    const double edge = argc > 5 ? std::atof(argv[5]) : size;
    Polyhedron polyhedron;
    {
        std::ifstream in(argv[1]);
        if (!(in >> polyhedron) || polyhedron.empty() || !polyhedron.is_closed()) {
            std::fprintf(stderr, "%s: not a closed polyhedron\n", argv[1]);
            return 1;
        }
    }
    Mesh_domain domain(polyhedron);
    auto wall0 = std::chrono::steady_clock::now();
    double cpu0 = cpu_seconds();
    domain.detect_features(angle);
    Mesh_criteria criteria(params::edge_size = edge, params::facet_angle = 25,
                           params::facet_size = size, params::facet_distance = 0.1 * size);
    C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
    double cpu = cpu_seconds() - cpu0;
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

    // Surface facets, oriented: the normal points away from the cell inside the domain.
    const Tr& tr = c3t3.triangulation();
    std::map<Tr::Vertex_handle, std::size_t> index;
    std::vector<K::Point_3> points;
    std::vector<std::size_t> faces;
    auto id = [&](Tr::Vertex_handle v) {
        auto it = index.find(v);
        if (it != index.end()) return it->second;
        std::size_t k = points.size();
        index.emplace(v, k);
        points.push_back(tr.point(v).point());
        return k;
    };
    for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
        Tr::Cell_handle c = f->first;
        int i = f->second;
        if (!c3t3.is_in_complex(c)) {
            // Use the mirror facet, seen from the inside cell.
            Tr::Facet m = tr.mirror_facet(*f);
            c = m.first;
            i = m.second;
        }
        Tr::Vertex_handle v[3];
        for (int k = 0; k < 3; ++k) v[k] = c->vertex(Tr::vertex_triple_index(i, k));
        K::Point_3 a = tr.point(v[0]).point(), b = tr.point(v[1]).point(),
                   d = tr.point(v[2]).point();
        bool flip = !tr.is_infinite(c->vertex(i)) &&
                    CGAL::orientation(a, b, d, tr.point(c->vertex(i)).point()) == CGAL::POSITIVE;
        // Keep the inside vertex on the negative side of the facet's normal.
        if (flip) std::swap(v[1], v[2]);
        for (int k = 0; k < 3; ++k) faces.push_back(id(v[k]));
    }
    std::FILE* out = std::fopen(argv[3], "w");
    if (!out) {
        std::fprintf(stderr, "%s: cannot write\n", argv[3]);
        return 1;
    }
    for (const auto& p : points) std::fprintf(out, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    for (std::size_t k = 0; k < faces.size(); k += 3)
        std::fprintf(out, "f %zu %zu %zu\n", faces[k] + 1, faces[k + 1] + 1, faces[k + 2] + 1);
    std::fclose(out);
    std::printf("{\"core\":%.4f,\"cpu\":%.4f,\"vertices\":%zu,\"triangles\":%zu,"
                "\"corners\":%zu,\"featureEdges\":%zu}\n",
                wall, cpu, points.size(), faces.size() / 3, (std::size_t)c3t3.number_of_corners(),
                (std::size_t)c3t3.number_of_edges_in_complex());
    return 0;
}
