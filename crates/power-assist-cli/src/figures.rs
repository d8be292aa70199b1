//! SVG figures in the manner of the paper's Figs. 7, 8 and 9: each recorded velocity with the
//! theory's fine line (eqs. 23 and 26), drawn by the shared chart code.

use std::path::Path;

use plotters::prelude::*;
use power_assist::experiments::Figure;
use power_assist::report::{Record, Reproduction};
use power_assist_plot::{draw, Chart, Series, Style};

/// The chart of one figure: the records the registry places in it.
pub fn figure(rep: &Reproduction, fig: Figure) -> Chart {
    let title = fig.name_and_title().1;
    let mut series = Vec::new();
    let records: Vec<&Record> = rep
        .records
        .iter()
        .filter(|r| r.scenario.figure == Some(fig))
        .collect();
    for (n, r) in records.iter().enumerate() {
        let pts = r
            .samples
            .iter()
            .map(|s| (s.t_s, s.omega_meas_rad_s))
            .collect();
        let short = r.scenario.title.split(':').next().unwrap_or(r.scenario.id);
        let calibration = power_assist::experiments::metrics(&r.scenario, &r.samples)
            .iter()
            .any(|m| m.role == power_assist::experiments::Role::Input);
        let role = if calibration {
            ", calibration input"
        } else {
            ""
        };
        series.push(Series {
            label: format!("{short} ({}{role})", r.scenario.id),
            points: pts,
            style: Style::Recorded(n),
        });
        let theory: Vec<(f64, f64)> = r
            .samples
            .iter()
            .step_by(20)
            .filter_map(|s| r.scenario.theory_velocity(s.t_s).map(|v| (s.t_s, v)))
            .collect();
        if !theory.is_empty() {
            series.push(Series {
                label: if n == 0 {
                    "theory (eq. 23/26)".into()
                } else {
                    String::new()
                },
                points: theory,
                style: Style::Theory,
            });
        }
    }
    let x_max = records
        .iter()
        .filter_map(|r| r.samples.last().map(|s| s.t_s))
        .fold(0.0, f64::max);
    Chart {
        title: title.to_string(),
        x_label: "time t (s)".into(),
        y_label: "angular velocity (rad/s)".into(),
        x_range: Some((0.0, x_max)),
        y_range: Some((-25.0, 100.0)),
        min_span: 1.0,
        series,
    }
}

/// Writes fig7.svg, fig8.svg and fig9.svg into `dir` (created if missing).
pub fn write_svgs(rep: &Reproduction, dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("--svg: cannot create {}: {e}", dir.display()))?;
    for fig in [Figure::Fig7, Figure::Fig8, Figure::Fig9] {
        let chart = figure(rep, fig);
        let prefix = fig.name_and_title().0;
        let path = dir.join(format!("{prefix}.svg"));
        let root = SVGBackend::new(&path, (960, 600)).into_drawing_area();
        draw(&root, &chart, 16).map_err(|e| format!("--svg: drawing {}: {e}", path.display()))?;
    }
    Ok(())
}
