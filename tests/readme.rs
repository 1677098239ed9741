//! docs/quantities.md holds the registry's quantity table, row for row.

#[test]
fn readme_lists_every_quantity() {
    let readme = include_str!("../docs/quantities.md");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(["quantities", "--markdown"])
        .output()
        .expect("the binary runs");
    let table = String::from_utf8(out.stdout).unwrap();
    for row in table.lines() {
        assert!(
            readme.contains(row),
            "docs/quantities.md lacks the row {row}; regenerate it with `granshear quantities --markdown`"
        );
    }
}
