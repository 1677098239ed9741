//! The explorer under load: 8 concurrent clients make 2000 requests on loopback, the mix
//! the page sends while a slider is dragged (figure, summary and ranges at a new θ, plus a
//! 200-point profile and an eval), against the server in-process with its default limits.
//! Asserts no error and p99 < 100 ms; prints p50, p99 and the latency of a 200-point
//! profile alone. Ignored by plain `cargo test` (it takes a few seconds of both cores):
//!
//! ```text
//! cargo test --release --test serve_load -- --ignored --nocapture
//! ```

mod http;

use http::{server, Client};
use std::time::{Duration, Instant};

const CLIENTS: usize = 8;
const REQUESTS: usize = 2000;

/// The `k`-th request of a client: θ moves through the heap's range as a drag would.
fn request(client: usize, k: usize) -> String {
    let theta = 20.5 + 9.0 * ((client * 977 + k * 31) % 1000) as f64 / 1000.0;
    match k % 5 {
        0 => format!("/api/figure?flow=heap&theta={theta}&points=200"),
        1 => format!("/api/summary?flow=heap&theta={theta}"),
        2 => format!("/api/ranges?flow=heap&theta={theta}"),
        3 => format!("/api/profile?flow=heap&theta={theta}&points=200"),
        _ => format!("/api/eval?quantity=heap-flux&theta={theta}"),
    }
}

fn percentile(sorted: &[Duration], q: f64) -> Duration {
    sorted[((sorted.len() - 1) as f64 * q).round() as usize]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

#[test]
#[ignore = "a load test: run on its own with --ignored (see the module docs)"]
fn eight_clients_2000_requests_no_error_p99_under_100_ms() {
    let address = server();
    // A 200-point heap profile alone, one client: the latency a drag sees.
    let mut one = Client::connect(address);
    let mut alone: Vec<Duration> = (0..50)
        .map(|k| {
            let start = Instant::now();
            let r = one.get(&format!("/api/profile?flow=heap&theta={}&points=200", 22.0 + 0.1 * k as f64));
            assert_eq!(r.status, 200, "{}", r.body);
            start.elapsed()
        })
        .collect();
    alone.sort();

    let start = Instant::now();
    let threads: Vec<_> = (0..CLIENTS)
        .map(|c| {
            std::thread::spawn(move || {
                let mut client = Client::connect(address);
                let mut times = Vec::with_capacity(REQUESTS / CLIENTS);
                let mut errors = Vec::new();
                for k in 0..REQUESTS / CLIENTS {
                    let path = request(c, k);
                    let t = Instant::now();
                    let r = client.get(&path);
                    times.push(t.elapsed());
                    if r.status != 200 {
                        errors.push(format!("{path}: {} {}", r.status, r.body));
                    }
                }
                (times, errors)
            })
        })
        .collect();
    let mut times = Vec::new();
    let mut errors = Vec::new();
    for t in threads {
        let (ts, es) = t.join().expect("a client thread");
        times.extend(ts);
        errors.extend(es);
    }
    let wall = start.elapsed();
    times.sort();
    let (p50, p99, max) = (percentile(&times, 0.5), percentile(&times, 0.99), times[times.len() - 1]);
    println!(
        "serve load: {} requests, {CLIENTS} clients, {} errors, {:.1} s wall ({:.0} req/s); \
         latency p50 {:.2} ms, p99 {:.2} ms, max {:.2} ms; a 200-point heap profile alone: p50 {:.2} ms, p99 {:.2} ms",
        times.len(),
        errors.len(),
        wall.as_secs_f64(),
        times.len() as f64 / wall.as_secs_f64(),
        ms(p50),
        ms(p99),
        ms(max),
        ms(percentile(&alone, 0.5)),
        ms(percentile(&alone, 0.99)),
    );
    assert_eq!(times.len(), REQUESTS);
    assert!(errors.is_empty(), "{} errors, first: {}", errors.len(), errors[0]);
    assert!(p99 < Duration::from_millis(100), "p99 = {:.2} ms", ms(p99));
}
