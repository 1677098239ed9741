//! The README's quantity table is the registry's, row for row.

#[test]
fn readme_lists_every_quantity() {
    let readme = include_str!("../README.md");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(["quantities", "--markdown"])
        .output()
        .expect("the binary runs");
    let table = String::from_utf8(out.stdout).unwrap();
    for row in table.lines() {
        assert!(
            readme.contains(row),
            "README lacks the row {row}; regenerate it with `granshear quantities --markdown`"
        );
    }
}
