//! Checks of the coefficient tables against the Runge–Kutta order conditions
//! (Butcher's rooted trees), so that a mistyped digit cannot hide: a wrong
//! coefficient breaks some condition far above rounding level.
//!
//! Unit tests only (`#[cfg(test)]`); the tables are in `tableau.rs`.

use super::tableau::{A, BHH, C, D, E5};

/// A rooted tree, represented by what the order conditions need: its order |t|,
/// its density γ(t), and its elementary weight at every stage, gᵢ(t).
struct Tree {
    order: usize,
    gamma: f64,
    g: [f64; 16],
}

fn a_times(g: &[f64; 16]) -> [f64; 16] {
    let mut out = [0.0; 16];
    for (i, o) in out.iter_mut().enumerate() {
        *o = (0..16).map(|j| A[i][j] * g[j]).sum();
    }
    out
}

/// All rooted trees up to `max_order`: a tree of order n is a root with a multiset
/// of subtrees whose orders add up to n − 1 (enumerated as non-increasing lists of
/// (order, index) so that each multiset appears once).
fn trees(max_order: usize) -> Vec<Vec<Tree>> {
    let mut by_order: Vec<Vec<Tree>> = vec![Vec::new(), vec![]];
    by_order[1].push(Tree { order: 1, gamma: 1.0, g: [1.0; 16] });
    for n in 2..=max_order {
        let mut lists = Vec::new();
        children(&by_order, n - 1, (n - 1, usize::MAX), &mut Vec::new(), &mut lists);
        let mut new = Vec::new();
        for list in lists {
            let mut g = [1.0; 16];
            let mut gamma = n as f64;
            for &(o, idx) in &list {
                let child: &Tree = &by_order[o][idx];
                let ag = a_times(&child.g);
                for i in 0..16 {
                    g[i] *= ag[i];
                }
                gamma *= child.gamma;
            }
            new.push(Tree { order: n, gamma, g });
        }
        by_order.push(new);
    }
    by_order
}

fn children(
    by_order: &[Vec<Tree>],
    remaining: usize,
    max_key: (usize, usize),
    current: &mut Vec<(usize, usize)>,
    out: &mut Vec<Vec<(usize, usize)>>,
) {
    if remaining == 0 {
        out.push(current.clone());
        return;
    }
    for o in (1..=remaining.min(max_key.0)).rev() {
        for idx in 0..by_order[o].len() {
            if (o, idx) > max_key {
                continue;
            }
            current.push((o, idx));
            children(by_order, remaining - o, (o, idx), current, out);
            current.pop();
        }
    }
}

fn weighted(w: &[f64; 16], t: &Tree) -> f64 {
    (0..16).map(|j| w[j] * t.g[j]).sum()
}

fn b() -> [f64; 16] {
    let mut b = [0.0; 16];
    b[..12].copy_from_slice(&A[12][..12]);
    b
}

#[test]
fn tree_count_is_right() {
    let t = trees(8);
    let counts: Vec<usize> = t.iter().skip(1).map(Vec::len).collect();
    assert_eq!(counts, vec![1, 1, 2, 4, 9, 20, 48, 115]);
}

#[test]
fn row_sums_equal_nodes() {
    for i in 0..16 {
        let s: f64 = A[i].iter().sum();
        assert!((s - C[i]).abs() < 1e-14, "row {i}: {s} vs {}", C[i]);
    }
}

#[test]
fn all_order_conditions_up_to_8_hold() {
    let b = b();
    let mut worst: f64 = 0.0;
    for t in trees(8).iter().flatten() {
        let defect = (weighted(&b, t) - 1.0 / t.gamma).abs() * t.gamma;
        worst = worst.max(defect);
        assert!(defect < 1e-12, "order {} tree: defect {defect:e}", t.order);
    }
    assert!(worst < 1e-12);
}

#[test]
fn method_is_not_of_order_9() {
    // Guard against a vacuous check: some 9th-order condition must fail.
    let b = b();
    let failed = trees(9)[9].iter().any(|t| (weighted(&b, t) * t.gamma - 1.0).abs() > 1e-6);
    assert!(failed);
}

#[test]
fn error_estimators_vanish_on_low_order_trees() {
    let b = b();
    let mut e5 = [0.0; 16];
    e5[..12].copy_from_slice(&E5);
    let mut e3 = b;
    e3[0] -= BHH[0];
    e3[8] -= BHH[1];
    e3[11] -= BHH[2];
    let all = trees(8);
    for t in all.iter().flatten() {
        if t.order <= 5 {
            assert!(weighted(&e5, t).abs() < 1e-12, "err5 order {}", t.order);
        }
        if t.order <= 3 {
            assert!(weighted(&e3, t).abs() < 1e-12, "err3 order {}", t.order);
        }
    }
    // And they do not vanish identically (an estimator of zero would be useless).
    assert!(all[6].iter().any(|t| weighted(&e5, t).abs() > 1e-6));
    assert!(all[4].iter().any(|t| weighted(&e3, t).abs() > 1e-6));
}

/// Weights w(s) of the continuous extension, y(x + s h) = y + h Σ wⱼ(s) kⱼ, read
/// off CONTD8 with r₁ = b, r₂ = e₁ − b, r₃ = 2b − e₁ − e₁₃, r₄₊ₘ = Dₘ.
fn dense_weights(s: f64) -> [f64; 16] {
    let b = b();
    let s1 = 1.0 - s;
    let mut w = [0.0; 16];
    for j in 0..16 {
        let e1 = if j == 0 { 1.0 } else { 0.0 };
        let e13 = if j == 12 { 1.0 } else { 0.0 };
        let conpar = D[0][j] + s * (D[1][j] + s1 * (D[2][j] + s * D[3][j]));
        let r3 = 2.0 * b[j] - e1 - e13;
        w[j] = s * (b[j] + s1 * ((e1 - b[j]) + s * (r3 + s1 * conpar)));
    }
    w
}

#[test]
fn dense_output_has_order_7() {
    let all = trees(8);
    for &s in &[0.1, 0.3, 0.5, 0.77, 1.0] {
        let w = dense_weights(s);
        for t in all.iter().flatten().filter(|t| t.order <= 7) {
            let want = s.powi(t.order as i32) / t.gamma;
            let defect = (weighted(&w, t) - want).abs() * t.gamma;
            assert!(defect < 1e-11, "s = {s}, order {}: {defect:e}", t.order);
        }
    }
    // Not order 8 in the interior (that is the published design: 7th order).
    let w = dense_weights(0.5);
    assert!(all[8].iter().any(|t| (weighted(&w, t) - 0.5f64.powi(8) / t.gamma).abs() * t.gamma > 1e-8));
}

#[test]
fn truncated_dense_outputs_have_orders_6_and_5() {
    // Basis of Dense::error_at: removing s⁴(1−s)³·r₇ leaves exactly order 6, and
    // removing s³(1−s)³·r₆ as well leaves exactly order 5.
    let all = trees(8);
    for &s in &[0.3, 0.5, 0.8] {
        let s1 = 1.0 - s;
        for (dropped, order) in [(1, 6), (2, 5)] {
            let mut w = dense_weights(s);
            for (j, wj) in w.iter_mut().enumerate() {
                *wj -= s.powi(4) * s1.powi(3) * D[3][j];
                if dropped == 2 {
                    *wj -= s.powi(3) * s1.powi(3) * D[2][j];
                }
            }
            let holds = |q: usize| {
                all[q]
                    .iter()
                    .all(|t| ((weighted(&w, t) - s.powi(q as i32) / t.gamma) * t.gamma).abs() < 1e-11)
            };
            assert!((1..=order).all(holds), "s = {s}: order below {order}");
            assert!(!holds(order + 1), "s = {s}: order above {order}");
        }
    }
}
