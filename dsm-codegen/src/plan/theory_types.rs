//! The beam theories as types.

use proc_macro2::TokenStream;

pub(crate) fn theory_types() -> TokenStream {
    TokenStream::new()
}
