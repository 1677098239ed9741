//! The flow registry (`granshear::flows::ALL`): every quantity belongs to exactly one flow,
//! names are unique, and every path a quantity declares in its flow's `flow!` block gives a
//! value at valid inputs (and a path it does not declare is refused). Which paths it has is
//! which functions its declaration sets, so there is no table to agree with; this is the
//! guard that a declared function answers rather than a user's command line.

mod common;

use common::valid_inputs;
use granshear::eval::{evaluate_with, Method, Options, Quantity, Rheology};
use granshear::model::ClosureSpec;
use granshear::report::profile::Flow;
use granshear::{Error, Params};

#[test]
fn every_quantity_belongs_to_exactly_one_flow() {
    for &q in Quantity::ALL {
        let owners: Vec<&str> =
            granshear::flows::ALL.iter().filter(|f| f.quantities.contains(&q)).map(|f| f.name).collect();
        assert_eq!(owners.len(), 1, "{} is listed by {owners:?}", q.name());
        assert_eq!(q.flow().name, owners[0]);
    }
    for flow in granshear::flows::ALL {
        assert!(!flow.quantities.is_empty(), "{} lists no quantity", flow.name);
        let same_name = granshear::flows::ALL.iter().filter(|f| f.name == flow.name).count();
        assert_eq!(same_name, 1, "two flows are named {}", flow.name);
    }
}

#[test]
fn a_quantity_has_a_path() {
    for &q in Quantity::ALL {
        assert!(q.has_closed_form() || q.has_general_path(), "{}: neither path", q.name());
        // Only the paper's model has a general path: the other models read no closure.
        if q.rheology() != Rheology::Paper {
            assert!(!q.has_general_path(), "{}: another model with a general path", q.name());
        }
    }
}

#[test]
fn names_are_unique_and_debug_is_the_constant() {
    let mut names: Vec<&str> = Quantity::ALL.iter().map(|q| q.name()).collect();
    names.sort_unstable();
    let before = names.len();
    names.dedup();
    assert_eq!(names.len(), before, "two quantities share a name");
    assert_eq!(format!("{:?}", Quantity::GravityPhiTop), "GravityPhiTop");
    assert_eq!(Quantity::from_name("gravity-phi-top").unwrap(), Quantity::GravityPhiTop);
    assert_ne!(Quantity::GravityPhiTop, Quantity::GravityPhiBottom);
}

/// Whether an error is the refusal of a path the quantity does not have.
fn refused(result: &Result<granshear::eval::Evaluation, Error>) -> bool {
    matches!(result, Err(Error::Unavailable { reason, .. })
        if reason.contains("no general-closure counterpart") || reason.contains("no numeric path"))
}

/// Every path a quantity declares gives a value at valid inputs, and the general path's two
/// instantiations agree: the paper's closure (`--method numeric`) and the same law built as
/// another closure (linear friction from μ to μ, a constant μ), which takes the `any` path.
#[test]
fn the_declared_paths_give_values() {
    let params = Params::default();
    let numeric = Options { method: Method::Numeric, ..Options::default() };
    let same_law =
        Options { closure: ClosureSpec::LinearFriction { mu_loose: params.mu }, ..Options::default() };
    let mut checked = (0, 0);
    for &q in Quantity::ALL {
        let inputs = valid_inputs(q);
        if q.has_closed_form() {
            // The model may answer with its own error (μ(I)'s heap has no stationary state
            // past μs), never with the refusal of a path it lacks.
            let closed = evaluate_with(q, &params, &inputs, &Options::default());
            assert!(
                !matches!(closed, Err(Error::Unavailable { .. })),
                "{}: declares a closed form: {closed:?}",
                q.name()
            );
            checked.0 += 1;
        }
        if q.rheology() != Rheology::Paper {
            continue;
        }
        let (paper, any) =
            (evaluate_with(q, &params, &inputs, &numeric), evaluate_with(q, &params, &inputs, &same_law));
        if q.has_general_path() {
            let paper = paper.unwrap_or_else(|e| panic!("{}: declares a general path, gives {e}", q.name()));
            let any = any.unwrap_or_else(|e| panic!("{}: the any-closure path gives {e}", q.name()));
            let (a, b) = (paper.value.unwrap_or(0.0), any.value.unwrap_or(0.0));
            assert!((a - b).abs() <= 1e-10 * a.abs().max(1e-300), "{}: {a} against {b}", q.name());
            checked.1 += 1;
        } else {
            assert!(refused(&paper) && refused(&any), "{}: declares closed only: {paper:?}", q.name());
        }
    }
    println!("closed forms asked: {}, general paths asked: {}", checked.0, checked.1);
    assert!(checked.0 >= 30 && checked.1 >= 15, "too few quantities asked: {checked:?}");
}

#[test]
fn the_numeric_method_follows_the_rows() {
    let numeric = Options { method: Method::Numeric, ..Options::default() };
    for &q in Quantity::ALL {
        let result = evaluate_with(q, &Params::default(), &valid_inputs(q), &numeric);
        if q.has_general_path() {
            assert!(result.is_ok(), "{}: {result:?}", q.name());
        } else {
            assert!(matches!(result, Err(Error::Unavailable { .. })), "{}: {result:?}", q.name());
        }
    }
}

#[test]
fn profiles_come_from_the_registry() {
    let names: Vec<&str> = Flow::all().map(Flow::name).collect();
    let with_profile: Vec<&str> =
        granshear::flows::ALL.iter().filter(|f| f.profile.is_some()).map(|f| f.name).collect();
    assert_eq!(names, with_profile);
    for flow in Flow::all() {
        assert_eq!(Flow::from_name(flow.name()).unwrap(), flow);
        // Only the paper's model has a gap column; only the heap's extent is a depth.
        assert_eq!(flow.columns().contains(&"gap"), flow.rheology() == Rheology::Paper, "{}", flow.name());
        assert_eq!(flow.has_depth(), flow.name() == "heap");
    }
}
