//! The present settings as the stability lab's linear loop: read by the main module (the
//! lab's readouts and the lessons that observe it) and by the on-demand module (the s-plane
//! and the α-β map it draws), so that both describe the same loop.

use power_assist::plant::WinchParams;
use power_assist::stability::LinearLoop;
use power_assist_i18n::tr;

use crate::settings::Settings;

/// The present settings as a linear loop, or why the linear picture does not apply.
pub fn linear_of(s: &Settings) -> Result<LinearLoop, String> {
    let (alpha, beta) = match s.law.as_str() {
        "variable" => {
            let c = s.compensation();
            (c.alpha, c.beta)
        }
        "gain-voltage" => (1.0 - 1.0 / s.gain, 1.0 - 1.0 / s.gain),
        "off" => (0.0, 0.0),
        _ => return Err(tr("stability.note-eq7")),
    };
    if s.ideal_sensors {
        return Err(tr("stability.note-ideal"));
    }
    Ok(LinearLoop {
        hand: s.hand(),
        ..LinearLoop::of(&s.loop_params(), alpha, beta)
    })
}

/// The loop a map describes: α and β cleared (they only move the present point), no hand
/// (the map's cells are simulated without one, so its lines are drawn without one too) and no
/// auxiliary weight (the map's release runs without it whatever the scene has).
pub fn map_shape(l: &LinearLoop) -> LinearLoop {
    LinearLoop {
        alpha: 0.0,
        beta: 0.0,
        hand: None,
        winch: WinchParams {
            aux_mass_kg: 0.0,
            ..l.winch
        },
        ..*l
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_is_drawn_for_what_its_cells_simulate() {
        // The defect this guards against: the map's lines included a hand its cells lack.
        let mut s = Settings {
            alpha: 0.5,
            hand_mass_kg: 1.0,
            aux_weight: true,
            ..Settings::default()
        };
        let with_hand = map_shape(&linear_of(&s).unwrap());
        s.hand_mass_kg = 0.0;
        s.aux_weight = false;
        s.alpha = 0.9;
        assert_eq!(with_hand, map_shape(&linear_of(&s).unwrap()));
        assert!(with_hand.hand.is_none() && with_hand.winch.aux_mass_kg == 0.0);
    }

    #[test]
    fn the_linear_picture_follows_the_law_and_says_when_it_does_not_apply() {
        let mut s = Settings {
            alpha: 0.9,
            ..Settings::default()
        };
        assert_eq!(linear_of(&s).unwrap().alpha, 0.9);
        s.alpha_on = false;
        assert_eq!(
            linear_of(&s).unwrap().alpha,
            0.0,
            "a term switched off counts as 0"
        );
        s.law = "gain-voltage".into();
        s.gain = 4.0;
        let l = linear_of(&s).unwrap();
        assert_eq!((l.alpha, l.beta), (0.75, 0.75));
        s.law = "gain-current".into();
        assert!(linear_of(&s).unwrap_err().contains("Eq. (7)"));
        s.law = "variable".into();
        s.ideal_sensors = true;
        assert!(linear_of(&s).unwrap_err().contains("Ideal sensors"));
    }
}
