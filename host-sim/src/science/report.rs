//! `host-sim report --out DIR`: writes every plot of host-sim and an `index.html` that shows
//! them together. The page records on load how many of its images rendered
//! (`data-rendered` / `data-total` on `<body>`), which the headless-browser test reads.

use crate::science::figures;
use crate::{boundary_cmd, curve, dauphin, sensitivity, simulate, validate};
use clap::Args as ClapArgs;
use std::path::PathBuf;

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Output folder.
    #[arg(long, default_value = "out/report")]
    pub out: PathBuf,
}

/// (file, caption) of every figure, in page order.
pub const FIGURES: [(&str, &str); 7] = [
    ("simulate/collective-steps_eta.svg", "Heave simulation of three −0.15° collective steps from hover (paper Fig. 12): momentum theory settles in a small descent, the calibrated RVM runs away to η ≈ −1.5; the markers show where the monitor first gives Caution and Warning."),
    ("dauphin_boundary.svg", "Dauphin: the N = 2 (Warning) and N = 3 (Caution) heave-stability boundaries of the calibrated RVM, Johnson's 2005 zero-damping region, and where the six synthetic test descents first show Caution and Warning."),
    ("dauphin_inflow.svg", "Dauphin: mean induced velocity of the calibrated RVM (N = 2) at the six flight-test speeds V_x/V_h, with momentum theory dashed."),
    ("validation.svg", "Castles & Gray (1951) wind-tunnel points against every model (axial descent, 3 blades)."),
    ("boundary.svg", "VRS boundary of the paper's constants: empty in the reduced model (see docs/model-and-calibration.md, Calibration); Johnson's region for reference."),
    ("curve/curve.svg", "Induced velocity ν(η) for 0–4 rings (calibrated constants), momentum theory and (P13)."),
    ("sensitivity/sensitivity_twist.svg", "The paper's full model (blade elements, rings, augmented three-state inflow; paper constants) on the Castles & Gray rotor at C_T 0.004: mean ν(η) for twist 0 to −22.5° (see docs/blade-element.md for the peak and autorotation changes against the test and the paper)."),
];

pub fn run(a: &Args) -> Result<(), String> {
    let out = &a.out;
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    dauphin::run_quiet(out)?;
    validate::run(&validate::Args {
        dataset: validate::Dataset::CastlesGray,
        data: None,
        ignore_columns: Vec::new(),
        models: vec!["all".into()],
        json: false,
        out: Some(out.clone()),
    })
    .map(|_| ())?;
    boundary_cmd::run(&boundary_cmd::Args {
        rotor: "dauphin".into(),
        preset: "paper".into(),
        rings: vec![2, 3],
        json: false,
        out: Some(out.clone()),
        emit: None,
        ct_range: None,
        mass_kg: None,
        density_kg_m3: None,
        load_factor: None,
        rotor_speed_fraction: None,
        name: String::new(),
    })?;
    curve::run(&curve::Args {
        rings: vec![0, 1, 2, 3, 4],
        mu_bar: 0.0,
        ct: 0.006,
        blades: 4,
        preset: "calibrated".into(),
        out: out.join("curve"),
    })?;
    simulate::run(&simulate::Args {
        scenario: simulate::Scenario::CollectiveSteps,
        rotor: "dauphin".into(),
        rings: 2,
        models: vec!["mt".into(), "rvm-paper".into(), "rvm-calibrated".into()],
        input: None,
        export_profile: None,
        out: out.join("simulate"),
        json: false,
    })?;
    sensitivity::run(&sensitivity::Args {
        study: sensitivity::Study::Twist,
        preset: "paper".into(),
        ct: 0.004,
        rings: 2,
        inflow: "three-state".into(),
        out: out.join("sensitivity"),
        json: false,
    })?;
    let noise = crate::science::noise_study::compute(
        crate::science::noise_study::REPORT_SEEDS,
        crate::science::noise_study::START_SEEDS,
    )?;
    crate::science::noise_study::write_json(&noise, out)?;
    figures::write(out, &noise)?;
    let mut html = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>vrs-monitor report</title>\n\
         <style>body{font-family:sans-serif;max-width:960px;margin:2em auto;color:#222}figure{margin:2em 0}\
         img{width:100%;border:1px solid #ccc}figcaption{font-size:0.95em;color:#444}</style>\n</head>\n<body>\n\
         <h1>vrs-monitor report</h1>\n<p>Written by <code>host-sim report</code>. Numbers behind each figure: the JSON files beside it; the figures the docs quote: <a href=\"FIGURES.md\">FIGURES.md</a>.</p>\n",
    );
    for (file, caption) in FIGURES {
        html.push_str(&format!(
            "<figure>\n<img src=\"{file}\" alt=\"{file}\">\n<figcaption>{caption}</figcaption>\n</figure>\n"
        ));
    }
    html.push_str(
        "<script>\nwindow.addEventListener('load', function () {\n  var imgs = document.images, ok = 0;\n  \
         for (var i = 0; i < imgs.length; i++) { if (imgs[i].complete && imgs[i].naturalWidth > 0) ok++; }\n  \
         document.body.setAttribute('data-rendered', ok);\n  document.body.setAttribute('data-total', imgs.length);\n});\n</script>\n</body>\n</html>\n",
    );
    let index = out.join("index.html");
    std::fs::write(&index, html).map_err(|e| format!("cannot write {}: {e}", index.display()))?;
    println!("wrote {}", index.display());
    Ok(())
}
