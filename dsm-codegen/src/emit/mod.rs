//! The emitter: IR -> Rust tokens (`quote`) -> pretty-printed source (`prettyplease`),
//! behind a header that names the source formulas, the passes and the guarantees.

pub mod expr;
pub mod kernel;

use proc_macro2::TokenStream;

/// Pretty-prints a token stream of items, with `header` (plain `//` comment lines, since
/// the file is `include!`d) in front.
pub fn render(header: &str, items: TokenStream) -> Result<String, syn::Error> {
    let file: syn::File = syn::parse2(items)?;
    let body = prettyplease::unparse(&file);
    let mut out = String::new();
    for line in header.lines() {
        if line.is_empty() {
            out.push_str("//\n");
        } else {
            out.push_str("// ");
            out.push_str(line);
            out.push('\n');
        }
    }
    out.push('\n');
    out.push_str(&body);
    Ok(out)
}
