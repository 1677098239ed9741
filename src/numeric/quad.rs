//! Double-exponential quadrature for integrands with endpoint singularities.
//!
//! # Why this module exists
//!
//! The integrals of granshear have integrable singularities at their ends: powers of
//! logarithms $(-\ln t)^a$, inverse square roots $t^{-1/2}$, square-root zeros
//! $(b-x)^{1/2}$, and logarithms of $\varphi_M - \varphi$ as $\varphi \to \varphi_M$, where
//! $\varphi_M - \varphi$ must be known to full relative precision and must not be formed as
//! a difference of two nearly equal numbers. The `quadrature` crate (0.1.2) was measured
//! on such integrals against 40-digit mpmath values (release build; the test
//! `tests/numeric_quadrature.rs` reproduces every number):
//!
//! * its `double_exponential::integrate` cuts the transformed variable at $|t| \le 3$,
//!   so no node comes closer than about $2\cdot10^{-14}(b-a)$ to an end. On
//!   $\int_0^1 \sqrt{-\ln t}/(0.65-0.15t)\\,dt$ it reaches $8.9\cdot10^{-15}$ at a target of
//!   $10^{-10}$ (49 evaluations) but only $9.8\cdot10^{-14}$ at $10^{-15}$ (385 evaluations),
//!   with an error estimate *below* the true error and nothing flagged; on
//!   $(-\ln t)^{3/2}$ it stops at $2\cdot10^{-12}$; on $\int_0^1 \cos x/\sqrt x\\,dx$ at
//!   $1.4\cdot10^{-7}$;
//! * its Clenshaw–Curtis rule is off by $3\cdot10^{-5}$ to $3\cdot10^{-3}$ on the same
//!   integrals.
//!
//! [`TanhSinh`] follows the design of Boost.Math's `tanh_sinh`: every node is stored as
//! its distance to the nearer end (the *complement* $1 - |x|$ on $[-1, 1]$), so nodes reach
//! within $\sim 10^{-304}(b-a)$ of the ends, and the integrand is handed both distances,
//! exact to rounding, next to the abscissa. On the 21 cases of the test suite (17 finite
//! with the singularities above, 4 semi-infinite) it is within $2.4\cdot10^{-16}$ relative
//! of mpmath, certified at `rel_tol` $= 10^{-15}$ by an estimate that bounds the true error
//! on every case and at every level, in 67–209 evaluations (835 for $1/(1+25x^2)$, whose
//! poles at $\pm i/5$ slow every double-exponential rule); the table is in the test's
//! output.
//!
//! ```
//! use granshear::numeric::quad::TanhSinh;
//! // The heap integral: -ln t from t near 0, from -ln(1 - (1 - t)) near 1.
//! let heap = |t: f64, ta: f64, tb: f64| {
//!     let minus_ln = if ta <= 0.5 { -ta.ln() } else { -(-tb).ln_1p() };
//!     minus_ln.sqrt() / (0.65 - 0.15 * t)
//! };
//! let r = TanhSinh { rel_tol: 1e-15, ..TanhSinh::default() }.integrate(heap, 0.0, 1.0);
//! assert!(r.converged && r.evaluations <= 110);
//! assert!((r.value - 1.491155214507895897972).abs() <= r.error_estimate);
//! ```
//!
//! # The rule
//!
//! On $[a, b]$ with $c = (b-a)/2$ and step $h = 2^{-k}$ (level $k$),
//! $$ x(t) = \tfrac{a+b}{2} + c \tanh\\!\big(\tfrac{\pi}{2}\sinh t\big), \qquad
//!    \int_a^b f\\,dx \approx c\\,h \sum_{j} w(jh)\\, f(x(jh)), \qquad
//!    w(t) = \frac{\tfrac{\pi}{2}\cosh t}{\cosh^2(\tfrac{\pi}{2}\sinh t)}. $$
//! The distance of a node with $t > 0$ to $b$ is $c\\,(1 - \tanh u) = 2c\\,e^{-2u}/(1+e^{-2u})$
//! with $u = \tfrac{\pi}{2}\sinh t$, evaluated without cancellation; $w = \tfrac{\pi}{2}\cosh
//! t\,(1-\tanh u)(1+\tanh u)$ never overflows. Level $k$ adds the nodes at odd multiples
//! of $2^{-k}$, so each level reuses all earlier evaluations. The trapezoid error of this
//! sum falls like $e^{-\alpha/h}$ for integrands analytic inside $(a, b)$: each level
//! roughly doubles the number of correct digits.
//!
//! Semi-infinite ranges use the exp-sinh rule $x = a + e^{\frac{\pi}{2}\sinh t}$,
//! $w = \tfrac{\pi}{2}\cosh t\\, e^{\frac{\pi}{2}\sinh t}$.

use std::f64::consts::FRAC_PI_2;
use std::sync::OnceLock;

/// The finest level of the precomputed node tables: the smallest step is $h = 2^{-8}$.
///
/// A full run to this level costs about $2 \cdot 6.1 \cdot 2^{8} \approx 3100$ evaluations.
///
/// ```
/// assert_eq!(granshear::numeric::quad::MAX_LEVEL, 8);
/// ```
pub const MAX_LEVEL: u32 = 8;

/// Largest $t$ of the tanh-sinh table. At $t = 6.1$ the complement
/// $1-\tanh(\frac{\pi}{2}\sinh t) \approx 1.4\cdot10^{-304}$ is still a normal double.
const TS_T_MAX: f64 = 6.1;

/// Largest $|t|$ of the exp-sinh table: $e^{\pm\frac{\pi}{2}\sinh 6.7} \approx 10^{\pm 277}$,
/// far enough from overflow that the weight $\frac{\pi}{2}\cosh t\\,e^{u}$ stays finite.
const ES_T_MAX: f64 = 6.7;

/// A node term $|w f|$ below this fraction of $\int |w f|\\,dt$ is negligible; once the
/// tail of a side is negligible, later levels stop evaluating there. Chosen well below
/// the rounding floor so that trimming never decides the result.
const DROP: f64 = f64::EPSILON / 4.0;

/// The error estimate never goes below this many ulps of the $L^1$ sum $c\\,h\sum|w f|$:
/// the terms, weights and the integrand itself each carry about one rounding error.
const FLOOR_ULPS: f64 = 4.0;

/// The result of a quadrature.
///
/// `error_estimate` is meant as a bound on $|\text{value} - \int f|$ (not a standard
/// deviation); `converged` says whether it met the requested tolerance.
///
/// ```
/// use granshear::numeric::quad::TanhSinh;
/// let r = TanhSinh::default().integrate_fn(|x| x * x, 0.0, 1.0);
/// assert!(r.converged && (r.value - 1.0 / 3.0).abs() <= r.error_estimate);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integral {
    /// The estimate of $\int_a^b f\\,dx$.
    pub value: f64,
    /// An estimate of the absolute error, meant to bound it.
    pub error_estimate: f64,
    /// How many times the integrand was called.
    pub evaluations: u32,
    /// Whether `error_estimate` met the tolerance $\max(\text{rel\\\_tol}\\,|I|, \text{abs\\\_tol})$.
    pub converged: bool,
}

impl Integral {
    fn invalid(evaluations: u32) -> Self {
        Integral { value: f64::NAN, error_estimate: f64::INFINITY, evaluations, converged: false }
    }

    fn scaled(self, s: f64) -> Self {
        Integral { value: s * self.value, error_estimate: s.abs() * self.error_estimate, ..self }
    }
}

/// One refinement level of a run, as recorded by [`TanhSinh::trace`].
///
/// ```
/// use granshear::numeric::quad::TanhSinh;
/// let (_, levels) = TanhSinh::default().trace(|x, _, _| x.exp(), 0.0, 1.0);
/// assert_eq!(levels[0].level, 0);
/// assert!(levels.windows(2).all(|w| w[1].evaluations > w[0].evaluations));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelRecord {
    /// The level $k$; the step is $h = 2^{-k}$.
    pub level: u32,
    /// The trapezoid value $I_k = c\\,h\sum_j w_j f_j$ over all nodes so far.
    pub value: f64,
    /// The $L^1$ sum $c\\,h\sum_j |w_j f_j|$.
    pub l1: f64,
    /// The error estimate reported if the run stopped at this level.
    pub error_estimate: f64,
    /// Integrand calls made up to and including this level.
    pub evaluations: u32,
}

/// Tanh-sinh (double exponential) quadrature with nodes measured from the nearer end.
///
/// For $[a, b]$ with both ends finite the rule is
/// $x = \frac{a+b}{2} + \frac{b-a}{2}\tanh(\frac{\pi}{2}\sinh t)$ (see the module docs);
/// for $[a, \infty)$ it is exp-sinh, $x = a + e^{\frac{\pi}{2}\sinh t}$; $(-\infty, b]$ is
/// the mirror image and $(-\infty, \infty)$ is split at 0.
///
/// Levels halve the step until the error estimate is at most
/// $\max(\text{rel\\\_tol}\\,|I|, \text{abs\\\_tol})$, with at least levels 0–3 evaluated
/// (fewer only if `max_levels` < 3). The estimate is
/// $$ E_k = \max\\!\big(\hat d_k,\\; 4\varepsilon\\, L^1_k\big) + T_k, $$
/// where $d_k = |I_k - I_{k-1}|$, $L^1_k = c\\,h\sum|w f|$, $T_k$ is $c\\,|w f|$ at the
/// outermost node used on each side (a bound on the discarded tail of the $t$ integral,
/// which decays double exponentially beyond it), and, with $\rho_k = d_k/d_{k-1}$,
/// $$ \hat d_k = d_k \max\\!\big(1, \tfrac{\rho_k}{1-\rho_k}\big) \text{ if } \rho_k < 1
///    \text{ and } d_{k-1} \text{ is above the floor}, \qquad \hat d_k = d_k \text{ else}, $$
/// i.e. the last difference, enlarged to the sum of a geometric tail when convergence is
/// slower than halving per level.
///
/// # Why the estimate does not extrapolate
///
/// In the convergent regime each level roughly squares the relative error, so the error
/// of $I_k$ is typically near $d_k^2/L^1$, far below $d_k$, and one level could be saved
/// by reporting that. It is not safe: on $\int_{u_0 10^{-12}}^{u_0}\sqrt{\ln(u_0/u)}\\,du$
/// (a branch point $10^{-12}u_0$ outside the interval) the differences of levels 1–3
/// ($8.9\cdot10^{-3}$, $1.4\cdot10^{-6}$, $6\cdot10^{-14}$) look just like those of the heap
/// integral ($1.7\cdot10^{-2}$, $6.4\cdot10^{-6}$, $3.4\cdot10^{-13}$), yet the level-3 error is
/// $2.2\cdot10^{-15}$ against $4\cdot10^{-19}$ for the heap. Hence certifying $10^{-15}$ on the
/// heap integral costs level 4 (106 evaluations) although level 3 (56 evaluations) is
/// already exact: a loose `rel_tol` (say $10^{-12}$) typically returns far more digits
/// than it reports.
///
/// A run also stops, unconverged, once $\hat d_k$ is below the rounding floor or below
/// $T_k$: further levels cannot improve the estimate (this happens when $|I| \ll L^1$,
/// e.g. for a vanishing integral with `abs_tol` = 0, or when a strong singularity such as
/// $x^{-0.99}$ keeps mass beyond the last node).
///
/// # Semi-infinite ranges
///
/// Exp-sinh puts its $t = 0$ node at distance 1 from the finite end and spreads nodes
/// double exponentially both ways, from $10^{-277}$ to $10^{277}$; end singularities at the
/// finite end are handled as for tanh-sinh. Measured at the default tolerance: $e^{-z/\ell}$
/// converges in 185 evaluations for $\ell = 1$ and 144–865 for $\ell$ from $10^{-6}$ to
/// $10^{6}$ (substituting $z = \ell s$ brings it back to $\ell = 1$); algebraic decay
/// $(1+x)^{-p}$, $p$ from 1.1 to 4, takes 67–114. Oscillating integrands converge badly
/// or not at all and say so: $e^{-x}\cos 10x$ is right to $4\cdot10^{-17}$ but certified
/// only to $10^{-10}$ after 1438 evaluations; $\sin x/x$ is not integrable this way
/// (value 140, estimate 272, `converged` false).
///
/// A non-finite integrand value at a node (typically a node so close to an end that a
/// singular integrand overflows, or that $x$ rounds onto the end) is not added: that
/// side is truncated there for all later levels, and the discarded tail shows up in
/// $T_k$. A non-finite value at the midpoint gives `value` NaN and `converged` false.
///
/// ```
/// use granshear::numeric::quad::TanhSinh;
/// // int_0^1 ln(x) ln(1-x) dx = 2 - pi^2/6, with both logs from exact distances.
/// let r = TanhSinh::default().integrate(|_, xa, xb| xa.ln() * xb.ln(), 0.0, 1.0);
/// let exact = 2.0 - std::f64::consts::PI.powi(2) / 6.0;
/// assert!(r.converged && (r.value - exact).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TanhSinh {
    /// Relative tolerance on $|I|$. Values below about $4\varepsilon \approx 9\cdot10^{-16}$
    /// can only be met when the integrand does not change sign.
    pub rel_tol: f64,
    /// Absolute tolerance; needed for integrals that vanish or nearly cancel.
    pub abs_tol: f64,
    /// The finest level $k$ (step $2^{-k}$) that may be used; clamped to [`MAX_LEVEL`].
    pub max_levels: u32,
}

impl Default for TanhSinh {
    /// $\text{rel\\\_tol} = 10^{-14}$, $\text{abs\\\_tol} = 0$, `max_levels` = [`MAX_LEVEL`].
    ///
    /// ```
    /// let q = granshear::numeric::quad::TanhSinh::default();
    /// assert_eq!((q.rel_tol, q.abs_tol, q.max_levels), (1e-14, 0.0, 8));
    /// ```
    fn default() -> Self {
        TanhSinh { rel_tol: 1e-14, abs_tol: 0.0, max_levels: MAX_LEVEL }
    }
}

impl TanhSinh {
    /// $\int_a^b f\\,dx$ for an integrand `f(x, x - lo, hi - x)`, where
    /// $lo = \min(a,b)$, $hi = \max(a,b)$.
    ///
    /// The second and third arguments are the distances of the node to the two ends,
    /// computed from the transform (not by subtraction), so they are accurate to a few
    /// ulps *relative to themselves* even when they are $10^{-300}$; use them for every
    /// factor that is singular or vanishes at an end. Infinite ends are allowed; the
    /// distance to an infinite end is passed as `f64::INFINITY`. For $a > b$ the result is
    /// $-\int_b^a$. $a = b$ gives 0 without calling `f`; a NaN end gives a NaN value.
    ///
    /// ```
    /// use granshear::numeric::quad::TanhSinh;
    /// // A log singularity at phi_m, whose distance phi_m - phi is the third argument.
    /// let phi_m = 0.636;
    /// let r = TanhSinh::default().integrate(|_, _, d| -(d / phi_m).ln(), 0.0, phi_m);
    /// assert!((r.value - phi_m).abs() < 1e-15);
    /// // e^-x / sqrt(x) on [0, inf) = sqrt(pi)
    /// let r = TanhSinh::default().integrate(|x, xa, _| (-x).exp() / xa.sqrt(), 0.0, f64::INFINITY);
    /// assert!((r.value - std::f64::consts::PI.sqrt()).abs() < 1e-15);
    /// ```
    pub fn integrate<F: FnMut(f64, f64, f64) -> f64>(&self, f: F, a: f64, b: f64) -> Integral {
        self.run(f, a, b, None)
    }

    /// $\int_a^b f\\,dx$ for a plain integrand `f(x)`.
    ///
    /// Same as [`TanhSinh::integrate`] with the distances ignored. Near a singular end the
    /// abscissa $x$ itself is rounded (it is within about $\varepsilon|x|$ of the true
    /// node), so $f$ should not form $b - x$ or $\ln(1-x)$ from it; near-end nodes where
    /// it overflows are dropped, which the error estimate then reports.
    ///
    /// ```
    /// use granshear::numeric::quad::TanhSinh;
    /// let r = TanhSinh::default().integrate_fn(|x| 1.0 / (1.0 + 25.0 * x * x), -1.0, 1.0);
    /// assert!((r.value - 0.4 * 5f64.atan()).abs() < 1e-15);
    /// ```
    pub fn integrate_fn<F: FnMut(f64) -> f64>(&self, mut f: F, a: f64, b: f64) -> Integral {
        self.integrate(|x, _, _| f(x), a, b)
    }

    /// Like [`TanhSinh::integrate`], also returning the value and estimate at every level.
    ///
    /// For a run over $(-\infty, \infty)$ the records of the two halves follow each other.
    ///
    /// ```
    /// use granshear::numeric::quad::TanhSinh;
    /// let (r, levels) = TanhSinh::default().trace(|_, xa, _| xa.sqrt(), 0.0, 1.0);
    /// let last = levels.last().unwrap();
    /// assert_eq!((last.value, last.evaluations), (r.value, r.evaluations));
    /// ```
    pub fn trace<F: FnMut(f64, f64, f64) -> f64>(
        &self,
        f: F,
        a: f64,
        b: f64,
    ) -> (Integral, Vec<LevelRecord>) {
        let mut levels = Vec::new();
        let r = self.run(f, a, b, Some(&mut levels));
        (r, levels)
    }

    fn run<F: FnMut(f64, f64, f64) -> f64>(
        &self,
        mut f: F,
        a: f64,
        b: f64,
        mut trace: Option<&mut Vec<LevelRecord>>,
    ) -> Integral {
        if a.is_nan() || b.is_nan() {
            return Integral::invalid(0);
        }
        if a == b {
            return Integral { value: 0.0, error_estimate: 0.0, evaluations: 0, converged: true };
        }
        let (lo, hi, sign) = if a < b { (a, b, 1.0) } else { (b, a, -1.0) };
        let inf = f64::INFINITY;
        let r = match (lo.is_finite(), hi.is_finite()) {
            (true, true) => {
                // Halving first keeps c finite for ends near ±f64::MAX.
                let c = 0.5 * hi - 0.5 * lo;
                let eval = |node: Option<(Side, &TsNode)>| match node {
                    None => FRAC_PI_2 * f(lo + c, c, c),
                    Some((Side::Low, n)) => {
                        let (da, db) = (c * n.near, c * n.far);
                        n.w * f(lo + da, da, db)
                    }
                    Some((Side::High, n)) => {
                        let (da, db) = (c * n.far, c * n.near);
                        n.w * f(hi - db, da, db)
                    }
                };
                core(ts_table(), self, c, eval, trace)
            }
            (true, false) => core(es_table(), self, 1.0, |n| es_term(n, |s| f(lo + s, s, inf)), trace),
            (false, true) => core(es_table(), self, 1.0, |n| es_term(n, |s| f(hi - s, inf, s)), trace),
            (false, false) => {
                let right =
                    core(es_table(), self, 1.0, |n| es_term(n, |s| f(s, inf, inf)), trace.as_deref_mut());
                let left = core(es_table(), self, 1.0, |n| es_term(n, |s| f(-s, inf, inf)), trace);
                let value = left.value + right.value;
                let error_estimate = left.error_estimate + right.error_estimate;
                let tol = self.abs_tol.max(self.rel_tol * value.abs());
                Integral {
                    value,
                    error_estimate,
                    evaluations: left.evaluations + right.evaluations,
                    converged: error_estimate <= tol,
                }
            }
        };
        r.scaled(sign)
    }
}

/// Which half of the $t$ axis a node lies on: $t < 0$ (`Low`, near $a$ for tanh-sinh,
/// near $a$ or $0$ for exp-sinh) or $t > 0$ (`High`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    Low,
    High,
}

/// A tanh-sinh node at $t > 0$ and, by symmetry, at $-t$.
#[derive(Debug, Clone, Copy)]
struct TsNode {
    t: f64,
    /// $1 - \tanh u$, the distance to the nearer end over $c$.
    near: f64,
    /// $1 + \tanh u$, the distance to the farther end over $c$.
    far: f64,
    /// $w = \frac{\pi}{2}\cosh t\\,(1-\tanh u)(1+\tanh u)$.
    w: f64,
}

/// An exp-sinh node at $t > 0$ and its mirror at $-t$.
#[derive(Debug, Clone, Copy)]
struct EsNode {
    t: f64,
    /// $e^{u}$, $u = \frac{\pi}{2}\sinh t$: distance from the finite end at $+t$.
    big: f64,
    /// $e^{-u}$: distance at $-t$, computed directly rather than as $1/e^u$.
    small: f64,
    /// $\frac{\pi}{2}\cosh t$.
    ch: f64,
}

trait Node {
    fn t(&self) -> f64;
}

impl Node for TsNode {
    fn t(&self) -> f64 {
        self.t
    }
}

impl Node for EsNode {
    fn t(&self) -> f64 {
        self.t
    }
}

fn es_term<G: FnMut(f64) -> f64>(node: Option<(Side, &EsNode)>, mut g: G) -> f64 {
    match node {
        None => FRAC_PI_2 * g(1.0),
        Some((Side::Low, n)) => n.ch * n.small * g(n.small),
        Some((Side::High, n)) => n.ch * n.big * g(n.big),
    }
}

/// Nodes of level 0 ($t = 1, 2, \dots$) and of each level $k \ge 1$ (odd multiples of
/// $2^{-k}$), in increasing $t$, up to `t_max`.
struct Table<N> {
    levels: Vec<Vec<N>>,
}

fn build<N>(t_max: f64, node: impl Fn(f64) -> N) -> Table<N> {
    let mut levels = Vec::with_capacity(MAX_LEVEL as usize + 1);
    levels.push((1..).map(f64::from).take_while(|&t| t <= t_max).map(&node).collect());
    for k in 1..=MAX_LEVEL {
        let h = 0.5f64.powi(k as i32);
        levels.push(
            (1u32..).map(|j| f64::from(2 * j - 1) * h).take_while(|&t| t <= t_max).map(&node).collect(),
        );
    }
    Table { levels }
}

fn ts_table() -> &'static Table<TsNode> {
    static TABLE: OnceLock<Table<TsNode>> = OnceLock::new();
    TABLE.get_or_init(|| {
        build(TS_T_MAX, |t| {
            let u = FRAC_PI_2 * t.sinh();
            let e = (-2.0 * u).exp();
            let far = 2.0 / (1.0 + e);
            let near = e * far;
            TsNode { t, near, far, w: FRAC_PI_2 * t.cosh() * near * far }
        })
    })
}

fn es_table() -> &'static Table<EsNode> {
    static TABLE: OnceLock<Table<EsNode>> = OnceLock::new();
    TABLE.get_or_init(|| {
        build(ES_T_MAX, |t| {
            let u = FRAC_PI_2 * t.sinh();
            EsNode { t, big: u.exp(), small: (-u).exp(), ch: FRAC_PI_2 * t.cosh() }
        })
    })
}

/// A compensated sum (Knuth's branch-free two-sum): the terms of a level span hundreds of
/// orders of magnitude, and the rounding floor of the estimate assumes the sum adds no
/// error of its own.
#[derive(Debug, Clone, Copy, Default)]
struct Sum {
    s: f64,
    c: f64,
}

impl Sum {
    fn add(&mut self, x: f64) {
        let t = self.s + x;
        let x_part = t - self.s;
        self.c += (self.s - (t - x_part)) + (x - x_part);
        self.s = t;
    }
    fn value(&self) -> f64 {
        self.s + self.c
    }
}

/// The level-difference part $\hat d_k$ of the error estimate (see [`TanhSinh`]).
///
/// `d[j]` is $|I_j - I_{j-1}|$ ($j \ge 1$); `floor` is the rounding floor, below which a
/// difference is noise and says nothing about the rate.
fn difference_estimate(d: &[f64], floor: f64) -> f64 {
    let k = d.len() - 1;
    let dk = d[k];
    if k < 2 || d[k - 1] <= floor {
        return dk;
    }
    let rho = dk / d[k - 1];
    if rho < 1.0 {
        dk * (rho / (1.0 - rho)).max(1.0)
    } else {
        dk
    }
}

/// The level loop shared by tanh-sinh and exp-sinh. `term(None)` is the $t = 0$ term,
/// `term(Some((side, node)))` the term $w f$ at $\pm t$; the value is
/// `scale` $\cdot h \sum$ terms.
fn core<N: Node, E: FnMut(Option<(Side, &N)>) -> f64>(
    table: &Table<N>,
    cfg: &TanhSinh,
    scale: f64,
    mut term: E,
    mut trace: Option<&mut Vec<LevelRecord>>,
) -> Integral {
    let max_level = cfg.max_levels.min(MAX_LEVEL) as usize;
    let min_level = max_level.min(3);
    let sides = [Side::Low, Side::High];

    let center = term(None);
    let mut evaluations = 1u32;
    if !center.is_finite() {
        return Integral::invalid(evaluations);
    }
    let mut sum = Sum::default();
    sum.add(center);
    let mut l1 = center.abs();
    // Per side: nodes at t >= limit are skipped (negligible or non-finite there), and
    // (t, |term|) of the outermost node used bounds the part of the t integral cut off.
    let mut limit = [f64::INFINITY; 2];
    let mut outer = [(0.0, center.abs()); 2];

    // Level 0 walks outward until two consecutive terms are negligible: one zero of f
    // at a single node must not cut off a side whose mass lies further out.
    for (s, &side) in sides.iter().enumerate() {
        let mut first_negligible = None;
        for node in &table.levels[0] {
            let t = node.t();
            let v = term(Some((side, node)));
            evaluations += 1;
            if !v.is_finite() {
                limit[s] = t;
                break;
            }
            sum.add(v);
            l1 += v.abs();
            outer[s] = (t, v.abs());
            if l1 > 0.0 && v.abs() <= DROP * l1 {
                if let Some(t0) = first_negligible {
                    limit[s] = t0;
                    break;
                }
                first_negligible = Some(t);
            } else {
                first_negligible = None;
            }
        }
    }

    let mut values = [0.0f64; MAX_LEVEL as usize + 1];
    let mut diffs = [0.0f64; MAX_LEVEL as usize + 1];
    values[0] = scale * sum.value();
    let tail = |outer: &[(f64, f64); 2]| scale * (outer[0].1 + outer[1].1);
    let mut result =
        Integral { value: values[0], error_estimate: f64::INFINITY, evaluations, converged: false };
    if let Some(tr) = trace.as_deref_mut() {
        tr.push(LevelRecord {
            level: 0,
            value: values[0],
            l1: scale * l1,
            error_estimate: f64::INFINITY,
            evaluations,
        });
    }

    for k in 1..=max_level {
        let h = 0.5f64.powi(k as i32);
        for (s, &side) in sides.iter().enumerate() {
            let mut last = None;
            let mut non_finite = false;
            for node in &table.levels[k] {
                let t = node.t();
                if t >= limit[s] {
                    break;
                }
                let v = term(Some((side, node)));
                evaluations += 1;
                if !v.is_finite() {
                    limit[s] = t;
                    non_finite = true;
                    break;
                }
                sum.add(v);
                l1 += v.abs();
                if t > outer[s].0 {
                    outer[s] = (t, v.abs());
                }
                last = Some((t, v.abs()));
            }
            // The last node below the limit is the outermost new one; if it is negligible,
            // so is everything beyond it (double-exponential decay).
            if let (false, Some((t, v))) = (non_finite, last) {
                if v <= DROP * h * l1 {
                    limit[s] = limit[s].min(t);
                }
            }
        }
        values[k] = scale * h * sum.value();
        diffs[k] = (values[k] - values[k - 1]).abs();
        let l1_k = scale * h * l1;
        let floor = FLOOR_ULPS * f64::EPSILON * l1_k;
        let d_hat = difference_estimate(&diffs[..=k], floor);
        let estimate = d_hat.max(floor) + tail(&outer);
        let tol = cfg.abs_tol.max(cfg.rel_tol * values[k].abs());
        result =
            Integral { value: values[k], error_estimate: estimate, evaluations, converged: estimate <= tol };
        if let Some(tr) = trace.as_deref_mut() {
            tr.push(LevelRecord {
                level: k as u32,
                value: values[k],
                l1: l1_k,
                error_estimate: estimate,
                evaluations,
            });
        }
        // Beyond the floor (rounding) or the tail (nodes the table does not reach),
        // further levels cannot lower the estimate.
        if k >= min_level && (result.converged || d_hat <= floor.max(tail(&outer))) {
            break;
        }
    }
    if max_level == 0 {
        // One level gives no difference to estimate from; claim nothing.
        result.converged = false;
    }
    result
}
