pub fn canonical(_d: &crate::Document) -> String {
    String::new()
}
