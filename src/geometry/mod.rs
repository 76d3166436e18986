//! Geometry: the target frame from reflectors and the paper's angle decomposition.

pub mod euler;
pub mod frame;

pub use euler::{
    attitude_from_matrix, matrix_from_attitude, roll_pitch_from_up, rot_x, rot_y, rot_z,
    up_from_roll_pitch, Attitude,
};
pub use frame::{
    four_point_frame, four_point_frame_from, rotation_angle_between,
    smallest_eigenvector as smallest_eigenvector_for_tests, three_point_frame, FrameError,
};
