//! The formatter on hand-made cases, and on every example and test script: formatting twice
//! gives the same text, and the same tree as the original (which `format_source` checks).

use super::{format_source, FmtError};

fn fmt(src: &str) -> String {
    match format_source(src, 0) {
        Ok(t) => t,
        Err(e) => panic!("{e:?} for:\n{src}"),
    }
}

#[test]
fn statements_get_a_line_each_and_blocks_indent() {
    assert_eq!(
        fmt("real x=1;real y=2*x;\nif(x>0){write(x);}else{write(-x);}"),
        "real x = 1;\nreal y = 2 * x;\nif (x > 0) {\n    write(x);\n} else {\n    write(-x);\n}\n"
    );
}

#[test]
fn for_headers_stay_on_one_line() {
    assert_eq!(
        fmt("for(int i=0;i<3;++i){write(i);}\nfor(;;){break;}"),
        "for (int i = 0; i < 3; ++i) {\n    write(i);\n}\nfor (;;) {\n    break;\n}\n"
    );
}

#[test]
fn comments_survive_where_they_were() {
    let src = "// head\nreal x = 1;   // why\n/* block\n   two lines */\nwrite( /* inline */ x);\n";
    assert_eq!(
        fmt(src),
        "// head\nreal x = 1;   // why\n/* block\n   two lines */\nwrite(/* inline */ x);\n"
    );
}

#[test]
fn blank_lines_are_kept_at_most_one_and_trailing_space_goes() {
    assert_eq!(
        fmt("\n\nreal a = 1;   \n\n\n\nreal b = 2;\t\n\n"),
        "real a = 1;\n\nreal b = 2;\n"
    );
}

#[test]
fn implicit_scaling_and_path_joins_stay_tight() {
    assert_eq!(
        fmt("real x = 2;write(2x + 3(x-1));\ndraw((0,0)--(1,1)..cycle);write(x^2);"),
        "real x = 2;\nwrite(2x + 3(x - 1));\ndraw((0, 0)--(1, 1)..cycle);\nwrite(x^2);\n"
    );
    // `2 x` is not implicit scaling; `- -x` is not `--x`.
    let spaced = fmt("real x = 1; write(- -x);");
    assert_eq!(spaced, "real x = 1;\nwrite(- -x);\n");
}

#[test]
fn arrays_stay_inline_and_broken_expressions_indent() {
    assert_eq!(
        fmt("real[] a={1,2,3};\nreal[][] m={\n{1,2},\n{3,4}};\nwrite(a,\nm);"),
        "real[] a = {1, 2, 3};\nreal[][] m = {\n    {1, 2},\n    {3, 4}};\nwrite(a,\n    m);\n"
    );
}

#[test]
fn functions_ternaries_and_do_while() {
    assert_eq!(
        fmt("real f(real x){return x<0?-x:x;}\nint i=0;do{++i;}while(i<3);\nreal[] a={1,2,3};write(a[1]);"),
        "real f(real x) {\n    return x < 0 ? -x : x;\n}\nint i = 0;\ndo {\n    ++i;\n} while (i < 3);\nreal[] a = {1, 2, 3};\nwrite(a[1]);\n"
    );
}

#[test]
fn a_source_that_does_not_parse_is_refused() {
    assert!(matches!(
        format_source("real x = ;", 0),
        Err(FmtError::Syntax(_))
    ));
    assert!(matches!(
        format_source("write(1", 0),
        Err(FmtError::Syntax(_))
    ));
}

#[test]
fn every_example_and_test_script_formats_idempotently() {
    let root = env!("CARGO_MANIFEST_DIR");
    let mut files = Vec::new();
    for dir in [
        "examples",
        "tests/scripts",
        "tests/scripts/lib",
        "tests/asy",
        "tests/errors",
    ] {
        let Ok(entries) = std::fs::read_dir(format!("{root}/{dir}")) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "dq" || x == "asy") {
                files.push(p);
            }
        }
    }
    files.sort();
    assert!(files.len() > 20, "found only {} scripts", files.len());
    let mut formatted = 0;
    for p in &files {
        let src = std::fs::read_to_string(p).unwrap();
        let once = match format_source(&src, 0) {
            Ok(t) => t,
            // Scripts that test syntax errors are refused, as they should be.
            Err(FmtError::Syntax(_)) if p.parent().is_some_and(|d| d.ends_with("errors")) => {
                continue
            }
            Err(e) => panic!("{}: {e:?}", p.display()),
        };
        let twice = format_source(&once, 0).unwrap_or_else(|e| panic!("{}: {e:?}", p.display()));
        assert_eq!(once, twice, "{} is not formatted idempotently", p.display());
        assert_eq!(
            comments(&src),
            comments(&once),
            "{} lost or changed a comment",
            p.display()
        );
        formatted += 1;
    }
    assert!(
        formatted > files.len() / 2,
        "{formatted} of {}",
        files.len()
    );
}

/// The comments of a source, each line without its trailing white space.
fn comments(src: &str) -> Vec<String> {
    super::pieces::pieces(src, 0)
        .unwrap()
        .iter()
        .filter(|p| !matches!(p.kind, super::pieces::Kind::Token(_)))
        .map(|p| {
            p.text
                .split('\n')
                .map(str::trim_end)
                .collect::<Vec<_>>()
                .join("\n")
        })
        .collect()
}

#[test]
fn named_arguments_stay_tight_and_trailing_comments_keep_their_column() {
    assert_eq!(
        fmt("write(pi, digits = 4);\nreal f(real y = 2) { return y; }\nfor (int i = 0; i < 1; ++i) write(i);"),
        "write(pi, digits=4);\nreal f(real y = 2) {\n    return y;\n}\nfor (int i = 0; i < 1; ++i) write(i);\n"
    );
    assert_eq!(
        fmt(
            "real a = 1;      // one\nreal bb=2;       // two\nreal long_name_here = 3; // three\n"
        ),
        "real a = 1;      // one\nreal bb = 2;     // two\nreal long_name_here = 3; // three\n"
    );
}

#[test]
fn odd_corners_keep_their_meaning() {
    assert_eq!(
        fmt("int i = 0; do ++i; while (i < 3);\nwhile (false) ;\nwrite(a(i)   -1, !true, i--, 2*-i);\nint a(int n) { /* empty */ }"),
        "int i = 0;\ndo ++i;\nwhile (i < 3);\nwhile (false);\nwrite(a(i) - 1, !true, i--, 2 * -i);\nint a(int n) { /* empty */ }\n"
    );
    // A block comment inside a line is not aligned to its old column.
    assert_eq!(
        fmt("int i = 0;        if (i == 0) /* c */ write(i);"),
        "int i = 0;\nif (i == 0) /* c */ write(i);\n"
    );
}

#[test]
fn operator_values_stay_one_token() {
    assert_eq!(
        fmt("path p = graph(sin, 0, 1, operator ..);"),
        "path p = graph(sin, 0, 1, operator ..);\n"
    );
}

/// The layout alone (the parser of this branch does not know structs yet): structs,
/// `operator` definitions, `static` and `this` are tokens and braces like any other.
#[test]
fn structs_and_user_operators_lay_out_like_any_code() {
    let src = "struct Frame{real x=1;static int count;\nvoid operator init(real x){this.x=x;}}\n\
               Frame operator *(Frame a,Frame b){return new Frame;}";
    let pieces = super::pieces::pieces(src, 0).unwrap();
    assert_eq!(
        super::layout::layout(&pieces, 0),
        "struct Frame {\n    real x = 1;\n    static int count;\n    void operator init(real x) {\n        \
         this.x = x;\n    }\n}\nFrame operator *(Frame a, Frame b) {\n    return new Frame;\n}\n"
    );
}

#[test]
fn every_docs_snippet_that_parses_formats_idempotently() {
    let root = env!("CARGO_MANIFEST_DIR");
    let mut docs: Vec<_> = std::fs::read_dir(format!("{root}/docs"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.push(format!("{root}/README.md").into());
    let mut formatted = 0;
    for doc in &docs {
        let text = std::fs::read_to_string(doc).unwrap();
        for block in text.split("```asy").skip(1) {
            // The info string's rest of line, then the body up to the closing fence.
            let body = block.split_once('\n').map_or("", |b| b.1);
            let snippet = body.split("```").next().unwrap_or("");
            let Ok(once) = format_source(snippet, 0) else {
                continue; // a fragment, or a snippet showing an error
            };
            let twice = format_source(&once, 0)
                .unwrap_or_else(|e| panic!("{}: {e:?}\n{once}", doc.display()));
            assert_eq!(once, twice, "{}: not idempotent:\n{snippet}", doc.display());
            assert_eq!(comments(snippet), comments(&once), "{}", doc.display());
            formatted += 1;
        }
    }
    assert!(formatted > 20, "only {formatted} snippets");
}

#[test]
fn a_flat_chain_of_a_hundred_thousand_terms_formats_without_deep_recursion() {
    // The parser takes flat chains of any length; the check that the tokens are unchanged
    // is flat too (it once compared the trees' debug text, recursing once per term).
    let src = format!("write(1{});\n", " + 1".repeat(100_000));
    let formatted = std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(move || super::format_source(&src, 0).map(|t| t == src))
        .expect("a thread")
        .join()
        .expect("no overflow");
    assert!(matches!(formatted, Ok(true)), "{:?}", formatted.err());
}
