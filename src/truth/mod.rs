//! The ground truth the volume is measured against: not a twin of any
//! kernel, but an independent estimate of the same physics.

pub mod pathtrace;
