//! How the input shapes and the tool's files are written as JSON: the data set and the
//! text options (`datasetFromText`, the share state), the coefficient-set file and the
//! generator's data. Absent optional members are omitted, so that what is written reads
//! back unchanged (`tests/json.rs`).

use super::{Members, ToJson, Writer};
use crate::coefficient_set::{CoefficientSet, FitSummary, Instruments, SetParameters};
use crate::dataset::{
    Dataset, PoseInput, Reading, ReferenceAngles, Reflectors, Settings, SurveyAccuracy,
};
use crate::input::TextOptions;
use crate::share::ShareState;
use crate::synth::{SynthData, SynthParams, SynthPose};

impl ToJson for SetParameters {
    /// Only the model's parameters (absent ones omitted).
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.some("b1", &self.b1)
                .some("b2", &self.b2)
                .some("k1", &self.k1)
                .some("k2", &self.k2)
                .some("K", &self.K)
                .some("b", &self.b)
                .some("delta_alpha", &self.delta_alpha)
                .some("delta_beta", &self.delta_beta)
                .some("psi", &self.psi);
        });
    }
}

json_fields!(FitSummary {
    poses,
    rms_deg,
    max_abs_deg,
    loo_rms_deg,
    loo_max_abs_deg,
    pass,
    gof
});
json_fields!(Instruments {
    inclinometer,
    total_station,
    target,
    operator,
    notes
});

impl ToJson for CoefficientSet {
    /// `tolerance_deg`, `fit`, `created` omitted when absent.
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("format", &self.format)
                .field("version", &self.version)
                .field("model", &self.model)
                .field("angle_unit", &self.angle_unit)
                .field("parameters", &self.parameters)
                .some("tolerance_deg", &self.tolerance_deg)
                .some("fit", &self.fit)
                .some("created", &self.created)
                .field("instruments", &self.instruments);
        });
    }
}

/// The settings members (absent ones omitted), flat inside the enclosing object.
#[cfg_attr(ship, optimize(size))]
fn settings_members(s: &Settings, o: &mut Members) {
    o.some("tolerance_deg", &s.tolerance_deg)
        .some("frame", &s.frame)
        .some("survey", &s.survey)
        .some("inclinometer_sigma_deg", &s.inclinometer_sigma_deg)
        .some("reference_sigma_deg", &s.reference_sigma_deg)
        .some("rigid_tolerance_mm", &s.rigid_tolerance_mm);
}

impl ToJson for SurveyAccuracy {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("angle_sigma_arcsec", &self.angle_sigma_arcsec)
                .field("distance_sigma_mm", &self.distance_sigma_mm)
                .field("distance_ppm", &self.distance_ppm)
                .field("distance_m", &self.distance_m)
                .some("station_enh", &self.station_enh)
                .some("point_sigma_mm", &self.point_sigma_mm);
        });
    }
}

impl ToJson for Settings {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| settings_members(self, o));
    }
}

impl ToJson for Reflectors {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("a", &self.a)
                .field("b", &self.b)
                .field("c", &self.c)
                .some("d", &self.d);
        });
    }
}

json_fields!(ReferenceAngles {
    roll_deg,
    pitch_deg
});

/// The reading's two members, flat inside the enclosing object.
#[cfg_attr(ship, optimize(size))]
fn reading_members(r: &Reading, o: &mut Members) {
    match *r {
        Reading::Angles {
            roll_deg,
            pitch_deg,
        } => o
            .field("roll_deg", &roll_deg)
            .field("pitch_deg", &pitch_deg),
        Reading::Tilts {
            tilt_x_deg,
            tilt_y_deg,
        } => o
            .field("tilt_x_deg", &tilt_x_deg)
            .field("tilt_y_deg", &tilt_y_deg),
    };
}

impl ToJson for Reading {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| reading_members(self, o));
    }
}

impl ToJson for PoseInput {
    /// `reflectors`, `reference`, `reading_stats` omitted when absent, `excluded` when false.
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("id", &self.id)
                .some("reflectors", &self.reflectors)
                .some("reference", &self.reference)
                .field("inclinometer", &self.inclinometer);
            if self.excluded {
                o.field("excluded", &true);
            }
            o.some("reading_stats", &self.reading_stats);
        });
    }
}

impl ToJson for Dataset {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("poses", &self.poses);
            settings_members(&self.settings, o);
        });
    }
}

impl ToJson for TextOptions {
    #[cfg_attr(ship, optimize(size))]
    fn write_json(&self, w: &mut Writer) {
        w.object(|o| {
            o.field("columns", &self.columns)
                .field("points_format", &self.points_format)
                .field("reflectors", &self.reflectors)
                .field("reading_unit", &self.reading_unit)
                .field("reference_unit", &self.reference_unit)
                .field("reading_kind", &self.reading_kind);
            settings_members(&self.settings, o);
            o.field("excluded", &self.excluded);
        });
    }
}

json_fields!(ShareState {
    v,
    mode,
    points,
    readings,
    references,
    options,
    model,
    model_chosen,
    coefficients,
    apply_text,
    lang,
    instruments,
    apply_kind,
    apply_unit,
});

json_fields!(SynthParams {
    poses,
    tilt_range_deg,
    delta_alpha_deg,
    delta_beta_deg,
    psi_deg,
    scale,
    reflectors,
    half_width_m,
    half_height_m,
    point_sigma_mm,
    reading_sigma_deg,
    azimuth_deg,
    centre_m,
    raw_tilts,
    seed,
});
json_fields!(SynthPose {
    id,
    roll_deg,
    pitch_deg,
    azimuth_deg,
    points,
    reading
});
json_fields!(SynthData {
    poses,
    points_text,
    readings_text,
    params
});
