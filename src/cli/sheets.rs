//! `wovenfold sheets`: a net (JSON) to laser-cut SVG sheets and a true-scale PDF.

use super::{CliError, CliResult, read_text};
use clap::Args;
use std::path::{Path, PathBuf};
use wovenfold::net::Net;
use wovenfold::output::KitWriter;
use wovenfold::sheets::kit::{self, SheetFiles, SheetsRequest};
use wovenfold::sheets::material::Catalogue;

#[derive(Debug, Args)]
pub struct SheetsCmd {
    /// The net (JSON, from `wovenfold unfold`). Not needed with --list.
    pub net: Option<PathBuf>,
    /// Material name or a material TOML file.
    #[arg(long, default_value = "cardstock-300gsm")]
    pub material: String,
    /// Sheet: A4, Letter, A3, bed-600x400, bed-300x200, ... or WxH in mm.
    #[arg(long, default_value = "A4")]
    pub sheet: String,
    /// Copies of the net (1..=1000).
    #[arg(long, default_value_t = 1,
          value_parser = super::args::ranged::<usize>(1, wovenfold::job::MAX_COPIES as i128))]
    pub copies: usize,
    /// Colour profile: boxes, bureau, print, ...
    #[arg(long, default_value = "boxes")]
    pub profile: String,
    /// Extra catalogue files (materials, sheets, profiles) over the built-in templates.
    #[arg(long = "catalogue")]
    pub catalogues: Vec<PathBuf>,
    /// Do not write the PDF.
    #[arg(long)]
    pub no_pdf: bool,
    /// Laser profiles: put valley folds on mirrored back sheets (sheet-NN-back.svg) to be
    /// scored from the back, instead of on their own layer of the front.
    #[arg(long)]
    pub valleys_back: bool,
    /// Where the edge-match numbers go: faces, tabs (hidden once glued) or none.
    #[arg(long, default_value = "faces", value_parser = ["faces", "tabs", "none"])]
    pub labels: String,
    /// Font size of the edge-match numbers in mm (2.5..=20).
    #[arg(long, default_value_t = wovenfold::sheets::compose::DEFAULT_LABEL_MM)]
    pub label_mm: f64,
    /// List the available materials, sheets and profiles and exit.
    #[arg(long)]
    pub list: bool,
    /// Output directory (sheet-01.svg ..., sheets.pdf). It is replaced as a whole: a later run
    /// leaves none of an earlier run's sheets behind.
    #[arg(short = 'o', long, default_value = "sheets")]
    pub out: PathBuf,
    /// Write into a non-empty folder that holds no wovenfold kit (its other files are kept), or
    /// replace a kit of another command (`build`) there.
    #[arg(long)]
    pub force: bool,
}

/// Adds the rendered sheets to a kit (`dir` is the kit's folder); returns the file names.
pub fn add_files(out: &mut KitWriter, dir: &Path, files: &SheetFiles) -> Vec<String> {
    let mut names = Vec::new();
    for (i, svg) in files.svgs.iter().enumerate() {
        let name = format!("sheet-{:02}.svg", i + 1);
        out.add(dir.join(&name), svg.clone());
        names.push(name);
    }
    for (i, svg) in files.backs.iter().enumerate() {
        let name = format!("sheet-{:02}-back.svg", i + 1);
        out.add(dir.join(&name), svg.clone());
        names.push(name);
    }
    if let Some(pdf) = &files.pdf {
        out.add(dir.join("sheets.pdf"), pdf.clone());
        names.push("sheets.pdf".into());
    }
    names
}

/// Validated copy count.
pub fn check_copies(copies: usize) -> Result<(), CliError> {
    if copies == 0 || copies > wovenfold::job::MAX_COPIES {
        return Err(CliError::input(format!(
            "copies = {copies} is out of range: allowed 1..={}",
            wovenfold::job::MAX_COPIES
        )));
    }
    Ok(())
}

fn list(catalogues: &[PathBuf]) -> CliResult {
    let mut cat = Catalogue::builtin();
    for f in catalogues {
        cat.merge_file(f).map_err(CliError::input)?;
    }
    let mut text = String::from("materials:\n");
    for (n, m) in &cat.materials {
        text.push_str(&format!(
            "  {n:<22} kerf {} mm, {} folds, tabs {} mm\n",
            m.kerf_mm,
            m.fold.name(),
            m.tab_mm
        ));
    }
    text.push_str("sheets:\n");
    for (n, s) in &cat.sheets {
        text.push_str(&format!(
            "  {n:<22} {} x {} mm, margin {} mm\n",
            s.width_mm, s.height_mm, s.margin_mm
        ));
    }
    text.push_str("profiles:\n");
    for (n, p) in &cat.profiles {
        text.push_str(&format!("  {n:<22} {}\n", p.description));
    }
    super::print::out(&text)?;
    Ok(0)
}

pub fn run(c: SheetsCmd) -> CliResult {
    if c.list {
        return list(&c.catalogues);
    }
    check_copies(c.copies)?;
    let Some(path) = &c.net else {
        return Err(CliError::input("give the net JSON file (or --list)"));
    };
    let net = Net::from_json(&read_text(path)?)
        .map_err(|e| CliError::input(format!("{}: {e}", path.display())))?;
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "net".into());
    let req = SheetsRequest {
        nets: vec![(stem.clone(), net, c.copies)],
        material: c.material.clone(),
        sheet: c.sheet.clone(),
        profile: c.profile.clone(),
        catalogues: c.catalogues.clone(),
        title: format!("wovenfold: {stem}"),
        params_text: vec![
            format!("net {}", path.display()),
            format!("copies {}", c.copies),
        ],
        pdf: !c.no_pdf,
        valleys_from_back: c.valleys_back,
        options: wovenfold::sheets::compose::ComposeOptions {
            labels: wovenfold::sheets::compose::LabelMode::parse(&c.labels).unwrap_or_default(),
            label_mm: c.label_mm,
            ..Default::default()
        },
    };
    let files = kit::make_sheets(&req).map_err(CliError::input)?;
    let mut out = KitWriter::new(&c.out).kind("sheets").force(c.force);
    add_files(&mut out, &c.out, &files);
    out.commit().map_err(CliError::write)?;
    super::print::outln(kit::report_json(&files))?;
    Ok(0)
}
