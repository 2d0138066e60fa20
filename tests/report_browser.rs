//! `report.html` of a study opened in a real headless browser (Debian's Chromium, which
//! `.ci/run` installs): the page loads without console errors and its figure renders — the
//! screenshot has the variants' coloured lines, not only text. Skipped, saying so, where no
//! Chromium is installed.

#[path = "support/cli.rs"]
mod cli;
use cli::{scratch, text, wobble};

use std::path::PathBuf;
use std::process::Command;

/// The browser: `WOBBLE_CHROMIUM`, else `chromium` or `chromium-browser` on the PATH.
fn chromium() -> Option<PathBuf> {
    if let Ok(p) = std::env::var("WOBBLE_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    ["chromium", "chromium-browser"].iter().find_map(|name| {
        let found = Command::new("sh")
            .args(["-c", &format!("command -v {name}")])
            .output()
            .ok()?;
        let path = String::from_utf8_lossy(&found.stdout).trim().to_string();
        (found.status.success() && !path.is_empty()).then(|| PathBuf::from(path))
    })
}

#[test]
fn the_report_renders_in_a_headless_browser() {
    let Some(browser) = chromium() else {
        eprintln!(
            "skipped: no Chromium (install Debian's chromium package, or set WOBBLE_CHROMIUM)"
        );
        return;
    };
    let dir = scratch("report_browser", "study");
    let vehicle =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("vehicles/light-motorcycle.toml");
    let study = dir.join("study.toml");
    std::fs::write(
        &study,
        format!(
            "name = \"browser check\"\nkind = \"sweep\"\nvehicle = \"{}\"\nspeeds = \"10:50:2\"\n\
             [[variant]]\nname = \"rigid\"\n[[variant]]\nname = \"twist\"\n\
             set = {{ \"effects.frame-twist.stiffness\" = [20e3, 80e3] }}\n",
            vehicle.display()
        ),
    )
    .unwrap();
    let out = dir.join("out");
    let run = wobble(&[
        "study",
        &study.display().to_string(),
        "--out",
        &out.display().to_string(),
    ]);
    assert_eq!(run.status.code(), Some(0), "{}", text(&run.stderr));
    let shot = dir.join("report.png");
    let page = format!("file://{}", out.join("report.html").display());
    let chrome = Command::new(&browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--window-size=1200,2400",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--screenshot={}", shot.display()))
        .arg(&page)
        .output()
        .expect("the browser starts");
    let log = text(&chrome.stderr);
    assert!(chrome.status.success(), "{log}");
    let console: Vec<&str> = log.lines().filter(|l| l.contains("CONSOLE")).collect();
    assert!(console.is_empty(), "console messages: {console:?}");

    let decoder = png::Decoder::new(std::fs::File::open(&shot).expect("a screenshot"));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    let pixels: Vec<&[u8]> = buf[..info.buffer_size()].chunks(channels).collect();
    let coloured = pixels
        .iter()
        .filter(|p| {
            let (r, g, b) = (p[0] as i32, p[1] as i32, p[2] as i32);
            (r - g).abs().max((g - b).abs()).max((r - b).abs()) > 60
        })
        .count();
    let share = coloured as f64 / pixels.len() as f64;
    // text and table borders are grey; the figure's lines and unstable shading are coloured
    assert!(
        share > 0.002,
        "{:.4} % coloured pixels: the figure did not render",
        100.0 * share
    );
    let non_white = pixels
        .iter()
        .filter(|p| p[0] < 240 || p[1] < 240 || p[2] < 240)
        .count();
    assert!(
        non_white as f64 / pixels.len() as f64 > 0.02,
        "the page is nearly blank"
    );
}
