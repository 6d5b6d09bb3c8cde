//! Wall-clock seconds on both targets (`std::time::Instant` panics on wasm32-unknown-unknown).

/// Seconds since an arbitrary origin, monotonic enough for phase timings.
#[cfg(not(target_arch = "wasm32"))]
pub fn now() -> f64 {
    use std::sync::OnceLock;
    use std::time::Instant;
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed().as_secs_f64()
}

/// Seconds since an arbitrary origin (JavaScript's `Date.now()`, available in windows, workers
/// and Node alike).
#[cfg(target_arch = "wasm32")]
pub fn now() -> f64 {
    js_sys::Date::now() / 1000.0
}
