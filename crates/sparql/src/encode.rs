//! `application/x-www-form-urlencoded` and URL query encoding (RFC 3986 unreserved characters
//! pass, every other byte of the UTF-8 is `%XX`; a space is `%20`, which both readings of a form
//! body decode as a space).

/// `s` percent-encoded for a form body or a URL query component.
pub(crate) fn percent(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + s.len() / 4);
    for &b in s.as_bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~') {
            out.push(b as char);
        } else {
            out.push('%');
            out.push(char::from_digit(u32::from(b >> 4), 16).unwrap().to_ascii_uppercase());
            out.push(char::from_digit(u32::from(b & 15), 16).unwrap().to_ascii_uppercase());
        }
    }
    out
}

/// A form body of one field.
pub(crate) fn form(name: &str, value: &str) -> String {
    format!("{name}={}", percent(value))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reserved_and_non_ascii_bytes_are_escaped() {
        assert_eq!(percent("a b&c=d/é~"), "a%20b%26c%3Dd%2F%C3%A9~");
        assert_eq!(form("query", "ASK {}"), "query=ASK%20%7B%7D");
    }
}
