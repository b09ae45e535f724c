//! A minimal XML writer: escaping and number formatting the XSDs accept.

/// Escapes text for an attribute value.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A double in a form `xs:double` accepts that parses back to the same bits.
pub fn number(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_owned()
    } else if x == f64::INFINITY {
        "INF".to_owned()
    } else if x == f64::NEG_INFINITY {
        "-INF".to_owned()
    } else {
        format!("{x:?}")
    }
}

/// ` name="value"` with escaping.
pub fn attr(name: &str, value: &str) -> String {
    format!(" {name}=\"{}\"", escape(value))
}

/// ` name="value"` when present.
pub fn opt_attr(name: &str, value: Option<String>) -> String {
    value.map(|v| attr(name, &v)).unwrap_or_default()
}

/// A space-separated list.
pub fn list(items: impl IntoIterator<Item = usize>) -> String {
    items.into_iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_and_escape() {
        for x in [0.1, 1e-300, 5.84e-6, 1.0 / 3.0, 793.7_f64.sqrt()] {
            assert_eq!(number(x).parse::<f64>().ok(), Some(x));
        }
        assert_eq!(number(f64::INFINITY), "INF");
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
