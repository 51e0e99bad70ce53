//! Unit tests of [`super`].
use super::*;

#[test]
fn builtins_are_valid_and_complete() {
    let c = Catalogue::builtin();
    for m in [
        "paper-160gsm",
        "cardstock-300gsm",
        "greyboard-1mm",
        "polypropylene-0.5mm",
        "petg-0.3mm",
    ] {
        assert_eq!(c.material(m).unwrap().name, m);
    }
    for (s, w, h) in [
        ("A4", 210.0, 297.0),
        ("Letter", 215.9, 279.4),
        ("A3", 297.0, 420.0),
    ] {
        let sheet = c.sheet(s).unwrap();
        assert_eq!((sheet.width_mm, sheet.height_mm), (w, h));
    }
    assert_eq!(c.sheet("bed-600x400").unwrap().width_mm, 600.0);
    assert_eq!(c.sheet("a4").unwrap().name, "A4");
    for p in ["boxes", "bureau", "print"] {
        assert_eq!(c.profile(p).unwrap().name, p);
    }
    assert!(c.profile("print").unwrap().print);
    assert_eq!(c.profile("boxes").unwrap().stroke_mm, DEFAULT_STROKE_MM);
}

#[test]
fn wxh_sheets() {
    let c = Catalogue::builtin();
    let s = c.sheet("450 x 300 mm").unwrap();
    assert_eq!((s.width_mm, s.height_mm, s.margin_mm), (450.0, 300.0, 5.0));
    assert!(matches!(
        c.sheet("0x300"),
        Err(MaterialError::Invalid { .. })
    ));
    let e = c.sheet("A5").unwrap_err().to_string();
    assert!(
        e.contains("A4") && e.contains("bed-300x200") && e.contains("WIDTHxHEIGHT"),
        "{e}"
    );
}

#[test]
fn unknown_names_list_the_available_ones() {
    let c = Catalogue::builtin();
    let e = c.material("balsa").unwrap_err().to_string();
    assert!(
        e.contains("\"balsa\"") && e.contains("cardstock-300gsm"),
        "{e}"
    );
    let e = c.profile("rainbow").unwrap_err().to_string();
    assert!(e.contains("boxes, bureau, print"), "{e}");
}

#[test]
fn user_file_overrides_and_adds() {
    let mut c = Catalogue::builtin();
    let text = r##"
[material.cardstock-300gsm]
thickness_mm = 0.45
kerf_mm = 0.12
fold = "score"
dash_mm = 4.0
gap_mm = 1.0
bridge_mm = 1.0
tab_mm = 6.0

[sheet.bed-700x500]
width_mm = 700.0
height_mm = 500.0
margin_mm = 5.0
"##;
    c.merge_str(text, "mine.toml").unwrap();
    assert_eq!(c.material("cardstock-300gsm").unwrap().kerf_mm, 0.12);
    assert_eq!(
        c.material("cardstock-300gsm").unwrap().fold,
        FoldTreatment::Score
    );
    assert_eq!(c.sheet("bed-700x500").unwrap().height_mm, 500.0);
    assert!(c.material("paper-160gsm").is_ok());
}

#[test]
fn errors_name_file_and_key() {
    let mut c = Catalogue::builtin();
    let before = c.clone();
    let bad_value = "[material.x]\nthickness_mm = 1.0\nkerf_mm = -0.1\nfold = \"score\"\n\
                     dash_mm = 3.0\ngap_mm = 2.0\nbridge_mm = 2.0\ntab_mm = 5.0\n";
    let e = c.merge_str(bad_value, "mine.toml").unwrap_err().to_string();
    assert!(
        e.contains("mine.toml") && e.contains("material.x.kerf_mm") && e.contains("[0, 2]"),
        "{e}"
    );
    let unknown_key = "[material.x]\nthickness_mm = 1.0\nkerf = 0.1\n";
    let e = c
        .merge_str(unknown_key, "mine.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("mine.toml") && e.contains("material.x.kerf") && e.contains("unknown field"),
        "{e}"
    );
    let wrong_type = "[sheet.s]\nwidth_mm = \"wide\"\nheight_mm = 1.0\nmargin_mm = 0.0\n";
    let e = c
        .merge_str(wrong_type, "mine.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("sheet.s.width_mm"), "{e}");
    let missing = "[sheet.s]\nwidth_mm = 100.0\n";
    let e = c.merge_str(missing, "mine.toml").unwrap_err().to_string();
    assert!(e.contains("sheet.s") && e.contains("height_mm"), "{e}");
    let bad_fold = "[material.x]\nthickness_mm = 1.0\nkerf_mm = 0.1\nfold = \"fold\"\n";
    let e = c.merge_str(bad_fold, "mine.toml").unwrap_err().to_string();
    assert!(
        e.contains("material.x.fold") && e.contains("perforate"),
        "{e}"
    );
    assert_eq!(c, before, "a failed merge leaves the catalogue unchanged");
}

#[test]
fn profile_rules() {
    let mut c = Catalogue::builtin();
    let base = |annotation: &str, valley: &str, stroke: f64| {
        format!(
            "[profile.p]\nstroke_mm = {stroke}\n[profile.p.colours]\netch = \"#00FF00\"\n\
             fold-mountain = \"#FF00FF\"\nfold-valley = \"{valley}\"\ninner-cut = \"#0000FF\"\n\
             outer-cut = \"#000000\"\nannotation = \"{annotation}\"\ntab-fill = \"#FFFF00\"\n"
        )
    };
    assert!(
        c.merge_str(&base("#FF0000", "#00FFFF", 0.025), "p.toml")
            .is_ok()
    );
    let e = c
        .merge_str(&base("#000000", "#00FFFF", 0.025), "p.toml")
        .unwrap_err();
    assert!(e.to_string().contains("never be cut"), "{e}");
    let e = c
        .merge_str(&base("#FF0000", "#FF00FF", 0.025), "p.toml")
        .unwrap_err();
    assert!(e.to_string().contains("fold-valley"), "{e}");
    let e = c
        .merge_str(&base("#FF0000", "#0080FF", 0.025), "p.toml")
        .unwrap_err();
    assert!(e.to_string().contains("pure RGB"), "{e}");
    let e = c
        .merge_str(&base("#FF0000", "#00FFFF", 0.3), "p.toml")
        .unwrap_err();
    assert!(e.to_string().contains("profile.p.stroke_mm"), "{e}");
}
