//! The flow registry (`granshear::flows::ALL`) and the quantity table agree: every quantity
//! is computed by exactly one flow, and the paths its row claims (`closed`, `general`,
//! `both`) are the paths its flow gives — a quantity whose row says `closed` is refused by
//! the general path, and one whose row says `general` or `both` gets a value there. This is
//! the guard for "adding a flow": a row without its code, or code without its row, fails
//! here rather than at a user's command line.

mod common;

use common::valid_inputs;
use granshear::eval::{evaluate_with, Method, Options, Quantity, Rheology};
use granshear::flows::spec::Request;
use granshear::model::mu_i::MuIParams;
use granshear::model::PaperClosure;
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
        if q.flow().general.is_none() {
            assert!(!q.has_general_path(), "{}: its flow has no general path", q.name());
        }
    }
}

/// Whether an error is the refusal of a path the quantity does not have.
fn refused(result: &Result<granshear::eval::Evaluation, Error>) -> bool {
    matches!(result, Err(Error::Unavailable { reason, .. })
        if reason.contains("no general-closure counterpart") || reason.contains("has no closed form"))
}

#[test]
fn the_rows_claim_the_paths_the_flows_give() {
    let (params, mu_i) = (Params::default(), MuIParams::default());
    let paper = PaperClosure::new(params).unwrap();
    let mut checked = (0, 0);
    for &q in Quantity::ALL {
        let inputs = valid_inputs(q);
        let request = Request::new(q.name(), &params, &mu_i, &inputs);
        let flow = q.flow();
        if q.has_closed_form() {
            let closed = (flow.closed_form)(q, &request);
            assert!(!refused(&closed), "{}: row says closed, flow refuses: {closed:?}", q.name());
            checked.0 += 1;
        }
        if let Some(general) = flow.general {
            let result = (general.paper)(q, &paper, &request);
            let any =
                (general.any)(q, &granshear::model::ClosureSpec::Paper.build(&params).unwrap(), &request);
            if q.has_general_path() {
                let value =
                    result.unwrap_or_else(|e| panic!("{}: row says general, flow gives {e}", q.name()));
                assert_eq!(any.ok(), Some(value), "{}: the two instantiations differ", q.name());
                checked.1 += 1;
            } else {
                assert!(refused(&result) && refused(&any), "{}: row says closed only: {result:?}", q.name());
            }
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
