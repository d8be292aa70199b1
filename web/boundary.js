// @ts-check
// The seam between the page and its two wasm modules, declared once: the shape of every JSON
// text an export returns, and the one place it is decoded. The exports' own signatures are
// wasm-bindgen's (web/pkg*/**.d.ts, generated from the Rust); a browser test checks each shape
// below against what the Rust writes (tests/browser/boundary.test.mjs).

/** @typedef {import('./pkg/power_assist_web_main.js').Lab} Lab */
/** @typedef {import('./pkg-on-demand/power_assist_web_on_demand.js').ArmLab} ArmLab */
/** @typedef {import('./pkg-on-demand/power_assist_web_on_demand.js').Arena} Arena */
/** @typedef {import('./pkg-on-demand/power_assist_web_on_demand.js').StabilityDrawing} StabilityDrawing */
/** @typedef {typeof import('./pkg-on-demand/power_assist_web_on_demand.js')} Extra */

/**
 * The winch's settings (`Lab.settings_json`): the fields the page reads by name (a subset of
 * the model's settings table; the rest it hands back unchanged).
 * @typedef {object} Settings
 * @property {string} preset
 * @property {string} law
 * @property {boolean} aux_weight
 * @property {number} alpha
 * @property {number} beta
 * @property {number} gamma
 * @property {number} delta
 * @property {boolean} alpha_on
 * @property {boolean} beta_on
 * @property {boolean} gamma_on
 * @property {boolean} delta_on
 * @property {number} hat_j
 * @property {number} hat_fb
 * @property {number} hat_fc
 * @property {number} hat_g
 */

/**
 * The winch's readouts this frame (`Lab.readouts`).
 * @typedef {object} Readouts
 * @property {number} time_s
 * @property {number} velocity_rad_s the tacho's, as the controller reads it
 * @property {number} true_velocity_rad_s
 * @property {number} depth_m the weight below its start
 * @property {boolean} holding a hand (pointer or key) holds the weight
 * @property {number} weight_x the weight on the scene's canvas, CSS pixels
 * @property {number} weight_y
 * @property {number} px_per_m the scene's scale
 * @property {number} manual_torque_nm
 * @property {number} detected_torque_nm
 * @property {number} motor_torque_nm
 * @property {number} drum_radius_m
 * @property {string} status
 * @property {string} cue
 */

/**
 * A row of the preset's report (`Lab.preset_report`), as `reproduce --json` has it.
 * @typedef {object} ReportRow
 * @property {string | null} id
 * @property {string} quantity
 * @property {string} unit
 * @property {number | null} paper
 * @property {number | string | null} live
 * @property {[number, number] | null} band
 * @property {number | string | null} theory
 * @property {string} role
 * @property {string | null} note
 */

/**
 * @typedef {object} Report
 * @property {string} preset
 * @property {'running' | 'done' | 'last' | 'free'} state
 * @property {string} title
 * @property {ReportRow[]} rows
 */

/**
 * A preset of the model's registry (`Lab.presets_json`).
 * @typedef {object} Preset
 * @property {string} id
 * @property {string} menu
 * @property {string} title
 */

/**
 * A wire of the block diagram (`Lab.diagram_json`'s `probes`).
 * @typedef {object} DiagramProbe
 * @property {string} name its `data-probe`
 * @property {string} unit the unit `Lab.probe_values` gives it in
 * @property {string} chart the scope's chart it is drawn on
 * @property {boolean} applies the law in force has this wire
 */

/**
 * The block diagram for the law in force (`Lab.diagram_json`).
 * @typedef {object} Diagram
 * @property {'off' | 'gain-current' | 'gain-voltage' | 'variable'} law
 * @property {DiagramProbe[]} probes in the order of `Lab.probe_values`
 * @property {Record<string, string>} params each block's parameters, as text
 * @property {string[]} shown the scope's probes
 * @property {number} max at most this many probes on the scope
 */

/**
 * A guided lesson (`Lab.lessons_json`).
 * @typedef {object} Lesson
 * @property {string} id
 * @property {'winch' | 'arm'} screen
 * @property {string | null} preset
 * @property {string | null} standard_input the Estimators panel's input its task names
 * @property {'plots' | 'stability' | 'bode' | 'diagram' | 'estimators' | null} panel where on the Lab its task is done
 * @property {'pull-down' | 'let-go' | 'push-at-rest' | 'protocol' | 'arm-runs' | 'arm-tip-moved' | 'alpha-reached' | 'detectors-compared' | 'hunts-in-band' | 'margin-read' | 'probes-followed'} goal what ends its task
 * @property {string | null} baseline what its claim is shown against, in words ("α = 0, …")
 * @property {string | null} arm_preset the Arm screen's scenario it sets up
 * @property {string} title
 * @property {string} question
 * @property {string[]} choices
 * @property {number} answer
 * @property {string} task
 * @property {string} explain
 * @property {string} equation
 * @property {string} figure
 * @property {string} now_try
 */

/**
 * The lesson under way (`lesson_progress`, and `lesson_result` with the baseline, on both
 * handles).
 * @typedef {object} LessonProgress
 * @property {string | null} id
 * @property {boolean} done
 * @property {string} observation
 * @property {number | null} value the student's number beside the baseline's, once done
 * @property {number | null} baseline the same set-up without the lesson's term (null: none, or the weight did not move)
 * @property {string | null} unit their unit
 */

/**
 * @typedef {object} Mode
 * @property {number} frequency_hz
 * @property {number} damping_ratio
 * @property {number} real_per_s
 */

/**
 * The stability lab's linear analysis (`Lab.stability_json`): the numbers, or why the linear
 * picture does not apply to these settings.
 * @typedef {StabilityNumbers | StabilityRefused} Stability
 */

/**
 * @typedef {object} StabilityRefused
 * @property {false} ok
 * @property {string} note
 */

/**
 * @typedef {object} StabilityNumbers
 * @property {true} ok
 * @property {Mode | null} dominant
 * @property {'settles' | 'rings' | 'hunts' | 'runs away'} state
 * @property {number} overshoot how far the linear step response passes its final value (a fraction)
 * @property {number | null} ringing_alpha
 * @property {number | null} ringing_frequency_hz
 * @property {number} states the linear model's order
 * @property {number | null} alpha_limit
 * @property {number | null} limit_frequency_hz
 * @property {number} alpha
 * @property {number} beta
 */

/**
 * The loop gain's margins (`StabilityDrawing.draw_bode`), each null when there is none.
 * @typedef {object} BodeMargins
 * @property {number | null} gain_margin_db
 * @property {number | null} gain_margin_hz
 * @property {number | null} hunting_margin_db
 * @property {number | null} phase_margin_deg
 * @property {number | null} phase_margin_hz
 * @property {number | null} modulus_margin
 * @property {number | null} modulus_margin_hz
 * @property {string} summary
 */

/**
 * The α-β map's progress (`StabilityDrawing.map_work`).
 * @typedef {object} MapProgress
 * @property {number} done
 * @property {number} total
 * @property {boolean} running
 */

/**
 * The arm's readouts (`ArmLab.readouts`).
 * @typedef {object} ArmReadouts
 * @property {number[]} external
 * @property {number[]} detected
 * @property {string} apparent_mass
 * @property {string} cue what the physics does that a student would not expect, or empty
 * @property {boolean} has_post
 * @property {number} time_s
 */

/**
 * The arm's settings (`ArmLab.settings_json`): the law and its sliders by name.
 * @typedef {{ law: 'off' | 'gravity' | 'gain' | 'virtual' } & Record<string, unknown>} ArmSettings
 */

/**
 * @typedef {object} ArenaLiveRow
 * @property {string} id
 * @property {string} name
 * @property {boolean} shown
 * @property {number | null} now_n
 * @property {number | null} rms_error_n
 * @property {number | null} mean_error_n
 */

/**
 * The estimators' live values (`Arena.live_json`).
 * @typedef {object} ArenaLive
 * @property {ArenaLiveRow[]} rows
 * @property {number | null} true_now_n
 */

/**
 * @typedef {object} ArmJointLive
 * @property {number} joint
 * @property {number | null} true_now
 * @property {number | null} eq6_now
 * @property {number | null} momentum_now
 * @property {number | null} eq6_rms_error
 * @property {number | null} momentum_rms_error
 */

/**
 * The arm observer's live values (`ArmLab.observer_live_json`).
 * @typedef {object} ArmObserverLive
 * @property {ArmJointLive[]} joints
 */

/**
 * A standard input's table (`arena_table_json`).
 * @typedef {object} ArenaTable
 * @property {string} scenario
 * @property {string} title
 * @property {number} threshold_nm
 * @property {Record<string, boolean>} applies
 * @property {(Record<string, number | null> & { id: string, name: string })[]} rows
 * @property {string | null} observation
 */

/**
 * @typedef {object} IdentifiedRow
 * @property {string} name
 * @property {number} value
 * @property {number} truth
 * @property {string} unit
 * @property {number} std
 * @property {number} error
 * @property {number | null} share
 */

/**
 * An identification's result (`identify_json`, `identify_drag_json`).
 * @typedef {object} Identification
 * @property {IdentifiedRow[]} rows
 * @property {Record<string, number>} hat_errors
 * @property {number} samples
 * @property {string[]} notes
 */

/**
 * The one decoding of a JSON text an export returned, typed by the caller's shape.
 * @template T
 * @param {string} text
 * @returns {T}
 */
export function decode(text) {
  return JSON.parse(text);
}

/** The last settings text decoded, and its value. */
const last = { text: '', value: /** @type {Settings | null} */ (null) };

/**
 * The winch's settings, decoded only when their text changed; a copy the caller may change.
 * @param {Lab} lab
 * @returns {Settings}
 */
export function settingsOf(lab) {
  const text = lab.settings_json();
  if (text !== last.text || last.value === null) {
    last.text = text;
    last.value = decode(text);
  }
  return { .../** @type {Settings} */ (last.value) };
}
