//! The README's configuration reference stays complete.

#[test]
fn the_readme_documents_every_setting() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    for key in rec_lambda_sweep::config::KEYS.iter() {
        assert!(
            readme.contains(&format!("| `{}` |", key.path)),
            "README lacks `{}`: paste `rec-lambda keys`",
            key.path
        );
    }
    assert!(
        readme.contains(&rec_lambda_sweep::config::reference_markdown()),
        "README's reference is stale: paste `rec-lambda keys`"
    );
}
