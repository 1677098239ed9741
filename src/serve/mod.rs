//! `granshear serve`: a local explorer page and the JSON API behind it.
//!
//! Why: a newcomer to the model wants to see the profiles move as θ, μ, μN/μT or the
//! closure change, and to set the paper's model beside μ(I) on the same flow, without a
//! scene file per picture. The page is served by the binary, every asset embedded
//! (`include_str!`), so it works offline with nothing else installed.
//!
//! What: an [axum](https://docs.rs/axum) router ([`router`]) with the page at `/` and
//!
//! | endpoint | answers |
//! |---|---|
//! | `GET /api/flows` | every flow with a profile (from the registry), its inputs and parameters |
//! | `GET /api/quantities` | the object of `granshear quantities --json` |
//! | `GET /api/eval?quantity=…` | the object of `granshear eval --json` |
//! | `GET /api/profile?flow=…[&format=csv]` | the object of `granshear profile --format json` (or its CSV) |
//! | `GET /api/summary?flow=…` | every scalar quantity of the flow at the inputs given |
//! | `GET /api/ranges?flow=…` | each input's valid range at the parameters given ([`crate::api::ranges`]) |
//! | `GET /api/verify?…` | the object of `granshear verify --json` |
//! | `GET /api/figure?flow=…[&overlay=mui]` | the SVG of the profile figure the page shows |
//!
//! Query keys are the code names of the JSON `inputs` and `params` (θ in degrees). A bad
//! request (a value out of range, an unknown name, an input the quantity does not read, not
//! a number, too many points) is a 400 with `{"error": "<the CLI's one-line message>"}`.
//! Each computation runs off the async threads (`spawn_blocking`) behind a semaphore of one
//! permit per core, and a request that waits and computes longer than [`Limits::timeout`]
//! is a 503 with a message, never a hang.
//!
//! How tested: `tests/serve.rs` (every endpoint against the CLI's output, the 400s), the
//! load test `tests/serve_load.rs` (ignored by plain `cargo test`; 8 clients, 2000
//! requests), and the browser test `tests/browser/explorer.py` (headless Chromium).

pub mod backend;
pub mod figure;
pub mod overlay;

use axum::extract::{RawQuery, State};
use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::Router;
use serde_json::{json, Value};
use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::Semaphore;

/// The page and its assets, compiled into the binary.
const INDEX_HTML: &str = include_str!("page/index.html");
const APP_JS: &str = include_str!("page/app.js");
const STYLE_CSS: &str = include_str!("page/style.css");

/// How much a request may take.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    /// Computations at once (each on a blocking thread); more wait for a permit.
    pub solvers: usize,
    /// The longest a request may wait and compute before it is answered with a 503.
    pub timeout: Duration,
}

impl Default for Limits {
    /// One solver per core, 10 s.
    fn default() -> Self {
        let cores = std::thread::available_parallelism().map_or(2, |n| n.get());
        Limits { solvers: cores, timeout: Duration::from_secs(10) }
    }
}

#[derive(Clone)]
struct AppState {
    permits: Arc<Semaphore>,
    timeout: Duration,
}

/// Why a request was not answered with its result.
enum Refusal {
    /// The request is wrong: 400 and the CLI's message.
    Bad(String),
    /// The server could not answer in time: 503.
    Busy(String),
    /// A computation panicked (a bug): 500.
    Internal,
}

impl IntoResponse for Refusal {
    fn into_response(self) -> Response {
        let (status, message) = match self {
            Refusal::Bad(m) => (StatusCode::BAD_REQUEST, m),
            Refusal::Busy(m) => (StatusCode::SERVICE_UNAVAILABLE, m),
            Refusal::Internal => {
                (StatusCode::INTERNAL_SERVER_ERROR, "internal error (a bug: please report it)".into())
            }
        };
        (status, axum::Json(json!({ "error": message }))).into_response()
    }
}

/// Runs `work` on a blocking thread once a permit is free, within the time limit.
async fn solve<T: Send + 'static>(
    state: &AppState,
    work: impl FnOnce() -> Result<T, String> + Send + 'static,
) -> Result<T, Refusal> {
    let permits = state.permits.clone();
    let run = async move {
        let permit =
            permits.acquire_owned().await.map_err(|_| Refusal::Busy("the server is stopping".into()))?;
        // The permit moves into the thread: a computation that outlives its timeout still
        // holds it, so runaway work never exceeds the solver count.
        let joined = tokio::task::spawn_blocking(move || {
            let _permit = permit;
            work()
        })
        .await;
        match joined {
            Ok(result) => result.map_err(Refusal::Bad),
            Err(_) => Err(Refusal::Internal),
        }
    };
    match tokio::time::timeout(state.timeout, run).await {
        Ok(result) => result,
        Err(_) => Err(Refusal::Busy(format!(
            "the request took longer than {} s; ask for fewer points or a nearer case",
            state.timeout.as_secs_f64()
        ))),
    }
}

/// The query string as key–value pairs (percent-decoded).
fn pairs(query: Option<String>) -> Result<Vec<(String, String)>, Refusal> {
    let text = query.unwrap_or_default();
    serde_urlencoded::from_str::<Vec<(String, String)>>(&text)
        .map_err(|e| Refusal::Bad(format!("the query string is not key=value pairs: {e}")))
}

fn json_response(value: Value) -> Response {
    axum::Json(value).into_response()
}

fn text_response(content_type: &'static str, body: String) -> Response {
    ([(header::CONTENT_TYPE, HeaderValue::from_static(content_type))], body).into_response()
}

fn bytes_response(content_type: &'static str, body: Vec<u8>) -> Response {
    ([(header::CONTENT_TYPE, HeaderValue::from_static(content_type))], body).into_response()
}

/// A JSON endpoint over one backend function.
async fn endpoint(
    state: AppState,
    query: Option<String>,
    f: fn(&[(String, String)]) -> backend::Outcome,
) -> Result<Response, Refusal> {
    let pairs = pairs(query)?;
    solve(&state, move || f(&pairs)).await.map(json_response)
}

async fn eval(State(s): State<AppState>, RawQuery(q): RawQuery) -> Result<Response, Refusal> {
    endpoint(s, q, backend::eval).await
}

async fn summary(State(s): State<AppState>, RawQuery(q): RawQuery) -> Result<Response, Refusal> {
    endpoint(s, q, backend::summary).await
}

async fn ranges(State(s): State<AppState>, RawQuery(q): RawQuery) -> Result<Response, Refusal> {
    endpoint(s, q, backend::ranges).await
}

async fn verify(State(s): State<AppState>, RawQuery(q): RawQuery) -> Result<Response, Refusal> {
    endpoint(s, q, backend::verify).await
}

/// `/api/profile`: JSON, or CSV with `format=csv`.
async fn profile(State(s): State<AppState>, RawQuery(q): RawQuery) -> Result<Response, Refusal> {
    let mut pairs = pairs(q)?;
    let format = pairs.iter().position(|(k, _)| k == "format").map(|k| pairs.remove(k).1);
    match format.as_deref() {
        None | Some("json") => solve(&s, move || backend::profile_json(&pairs))
            .await
            .map(|json| bytes_response("application/json", json)),
        Some("csv") => solve(&s, move || backend::profile_csv(&pairs))
            .await
            .map(|csv| bytes_response("text/csv; charset=utf-8", csv)),
        Some(other) => Err(Refusal::Bad(format!("invalid value '{other}' for format: json or csv"))),
    }
}

/// `/api/figure`: the SVG, with the overlay's note in `x-granshear-note` and the
/// profiles' warnings (a JSON array) in `x-granshear-warnings`.
async fn figure(State(s): State<AppState>, RawQuery(q): RawQuery) -> Result<Response, Refusal> {
    let pairs = pairs(q)?;
    let drawn = solve(&s, move || figure::figure(&pairs)).await?;
    let mut response = text_response("image/svg+xml", drawn.svg);
    let headers = response.headers_mut();
    if let Some(note) = drawn.note.and_then(|n| HeaderValue::from_str(&percent_encode(&n)).ok()) {
        headers.insert("x-granshear-note", note);
    }
    let warnings = serde_json::to_string(&drawn.warnings).unwrap_or_else(|_| "[]".into());
    if let Ok(value) = HeaderValue::from_str(&percent_encode(&warnings)) {
        headers.insert("x-granshear-warnings", value);
    }
    Ok(response)
}

/// A header value carries ASCII only: the note's UTF-8 is percent-encoded (the page
/// decodes it with `decodeURIComponent`).
fn percent_encode(text: &str) -> String {
    text.bytes()
        .map(|b| match b {
            b'A'..=b'Z'
            | b'a'..=b'z'
            | b'0'..=b'9'
            | b' '
            | b'-'
            | b'_'
            | b'.'
            | b','
            | b'='
            | b':'
            | b'('
            | b')' => (b as char).to_string(),
            _ => format!("%{b:02X}"),
        })
        .collect()
}

/// The explorer's router: the page, its assets and the API.
///
/// ```
/// use granshear::serve::{router, Limits};
/// let app = router(Limits { solvers: 1, timeout: std::time::Duration::from_secs(2) });
/// # drop(app);
/// ```
pub fn router(limits: Limits) -> Router {
    let state =
        AppState { permits: Arc::new(Semaphore::new(limits.solvers.max(1))), timeout: limits.timeout };
    Router::new()
        .route("/", get(|| async { text_response("text/html; charset=utf-8", INDEX_HTML.to_string()) }))
        .route(
            "/app.js",
            get(|| async { text_response("text/javascript; charset=utf-8", APP_JS.to_string()) }),
        )
        .route(
            "/style.css",
            get(|| async { text_response("text/css; charset=utf-8", STYLE_CSS.to_string()) }),
        )
        .route("/api/flows", get(|| async { json_response(backend::flows()) }))
        .route("/api/quantities", get(|| async { json_response(backend::quantities()) }))
        .route("/api/eval", get(eval))
        .route("/api/profile", get(profile))
        .route("/api/summary", get(summary))
        .route("/api/ranges", get(ranges))
        .route("/api/verify", get(verify))
        .route("/api/figure", get(figure))
        .fallback(|| async { Refusal::Bad("no such page; the API is under /api/".into()).into_response() })
        .with_state(state)
}

/// Serves the explorer on `listener` until `shutdown` resolves.
pub async fn serve_until(
    listener: tokio::net::TcpListener,
    limits: Limits,
    shutdown: impl std::future::Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    axum::serve(listener, router(limits)).with_graceful_shutdown(shutdown).await
}

/// `granshear serve`: binds `host:port` (port 0 picks a free one), calls `ready` with the
/// address bound, and serves until Ctrl-C.
pub fn run(host: &str, port: u16, ready: impl FnOnce(SocketAddr)) -> std::io::Result<()> {
    let runtime = tokio::runtime::Builder::new_multi_thread().enable_all().build()?;
    runtime.block_on(async {
        let listener = tokio::net::TcpListener::bind((host, port)).await?;
        ready(listener.local_addr()?);
        let ctrl_c = async {
            // If the signal handler cannot be installed the server runs until killed.
            if tokio::signal::ctrl_c().await.is_err() {
                std::future::pending::<()>().await;
            }
        };
        serve_until(listener, Limits::default(), ctrl_c).await
    })
}
