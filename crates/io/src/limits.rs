//! The size limits of every format read, in one place. A file, or a part of one, beyond its
//! limit is refused with an error that names the file and the limit, before it is read into
//! memory. Each format module re-exports its own under a short name (`segments::MAX_FILE_BYTES`,
//! `bvh::MAX_JOINTS`, ...).

/// Bytes of a segments file (JSON Lines).
pub const SEGMENTS_FILE_BYTES: u64 = 4 << 30;

/// Points of one segment of a segments file (`points`; the shoulders must match it).
pub const SEGMENT_POINTS: usize = 1_000_000;

/// Bytes of a TUM Kitchen poses, labels or objects file.
pub const TUM_FILE_BYTES: u64 = 4 << 30;

/// Bytes of a step-vector file (`.npy`).
pub const STEPS_FILE_BYTES: u64 = 64 << 30;

/// Step vectors per row of a step-vector file.
pub const STEPS_COMPONENTS: usize = 100_000;

/// Bytes of the header of a step-vector file (`.npy`).
pub const STEPS_HEADER_BYTES: usize = 1 << 16;

/// Bytes of a points CSV.
pub const POINTS_FILE_BYTES: u64 = 1 << 30;

/// Points (rows) of one points CSV.
pub const POINTS_ROWS: usize = 10_000_000;

/// Bytes of an assignments file.
pub const ASSIGNMENTS_FILE_BYTES: u64 = 1 << 30;

/// Bytes of a model file (JSON).
pub const MODEL_FILE_BYTES: u64 = 1 << 30;

/// Bytes of a Vicon trajectory export (CSV).
pub const VICON_FILE_BYTES: u64 = 1 << 30;

/// Bytes of a C3D file.
pub const C3D_FILE_BYTES: u64 = 1 << 31;

/// Bytes of a BVH file.
pub const BVH_FILE_BYTES: u64 = 1 << 30;

/// Joints of a BVH skeleton: bvh_anim finds each joint's parent by a scan of the joints before
/// it (quadratic in their number); real skeletons have tens to a few hundred.
pub const BVH_JOINTS: usize = 1024;

/// Nesting depth of a BVH skeleton's joints.
pub const BVH_DEPTH: usize = 256;
