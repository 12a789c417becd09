//! Top-down recognition of one segment: a global descriptor (footprint extents, height, grey
//! statistics) and the segment's mean FPFH, matched against reference views rendered from the
//! model database with the same simulated sensor and the same bottom-up pipeline. The
//! reference library is built once per process and shared.

use super::bottom_up::{BottomUpParams, Segment, segment_cloud};
use super::fpfh::{BINS, Histogram, fpfh, normals};
use super::geometry::{Cell, Grid, Orientation};
use super::models::ModelDb;
use super::scene::{Camera, Placed};
use super::segment::{Neighbours, voxelise};
use super::sensor::{SensorConfig, World, capture};
use parry3d::math::Vec3;
use rayon::prelude::*;

/// Parameters of the descriptor and of the match.
#[derive(Clone, Debug)]
pub struct RecognitionParams {
    pub voxel: f32,
    pub normal_radius: f32,
    pub fpfh_radius: f32,
    /// Scales of the global descriptor's terms (metres, grey levels).
    pub extent_scale: f32,
    pub grey_scale: f32,
    pub fpfh_weight: f32,
}

impl Default for RecognitionParams {
    fn default() -> Self {
        RecognitionParams { voxel: 0.004, normal_radius: 0.01, fpfh_radius: 0.014, extent_scale: 0.004, grey_scale: 12.0, fpfh_weight: 60.0 }
    }
}

#[derive(Clone, Debug)]
pub struct Descriptor {
    pub extents: [f32; 3],
    pub grey_mean: f32,
    pub grey_median: f32,
    /// Mean FPFH over the segment, each block normalised to sum 1.
    pub fpfh: Histogram,
}

/// Describe a segment seen from `viewpoint` (table frame).
pub fn describe(seg: &Segment, viewpoint: Vec3, p: &RecognitionParams) -> Descriptor {
    let (pts, _) = voxelise(&seg.points, p.voxel);
    let nb = Neighbours::new(&pts.iter().map(|v| v.to_array()).collect::<Vec<_>>());
    let ns = normals(&pts, &nb, p.normal_radius, viewpoint);
    let mut mean = [0.0f32; 3 * BINS];
    for h in fpfh(&pts, &ns, &nb, p.fpfh_radius) {
        mean.iter_mut().zip(h).for_each(|(m, x)| *m += x);
    }
    for block in mean.chunks_mut(BINS) {
        let s: f32 = block.iter().sum();
        if s > 0.0 {
            block.iter_mut().for_each(|x| *x /= s);
        }
    }
    Descriptor { extents: seg.extents(), grey_mean: seg.grey_mean, grey_median: seg.grey_median, fpfh: mean }
}

fn distance(a: &Descriptor, b: &Descriptor, p: &RecognitionParams) -> f32 {
    let ext: f32 = a.extents.iter().zip(&b.extents).map(|(x, y)| ((x - y) / p.extent_scale).powi(2)).sum();
    let grey = ((a.grey_mean - b.grey_mean) / p.grey_scale).powi(2) + ((a.grey_median - b.grey_median) / p.grey_scale).powi(2);
    let chi2: f32 = a.fpfh.iter().zip(&b.fpfh).map(|(x, y)| if x + y > 0.0 { (x - y).powi(2) / (x + y) } else { 0.0 }).sum::<f32>() / 3.0;
    ext + grey + p.fpfh_weight * chi2
}

#[derive(Clone, Debug, PartialEq)]
pub struct Recognition {
    pub model: usize,
    /// Posterior-like share of the best model among all models, in (0, 1].
    pub confidence: f32,
}

#[derive(serde::Serialize, serde::Deserialize)]
struct CachedRef {
    model: usize,
    extents: [f32; 3],
    grey: [f32; 2],
    fpfh: Vec<f32>,
}

struct Reference {
    model: usize,
    desc: Descriptor,
}

pub struct Library {
    refs: Vec<Reference>,
    n_models: usize,
    pub params: RecognitionParams,
}

/// Where reference views are taken: cells spread over the default work area, so the
/// references see the objects from the angles a scene shows them at.
const VIEW_CELLS: [(u32, u32); 2] = [(0, 0), (3, 2)];
const VIEW_YAWS_DEG: [f32; 2] = [0.0, 25.0];

impl Library {
    /// Render every model in every orientation from several viewpoints and describe it.
    pub fn build(db: &ModelDb, params: RecognitionParams) -> Library {
        let grid = Grid { cols: 5, rows: 3, cell: 0.15 };
        let camera = Camera::kinect(&grid);
        let pose = camera.pose();
        let mut jobs = Vec::new();
        for model in 0..db.models.len() {
            for ori in Orientation::ALL {
                for (v, &(i, j)) in VIEW_CELLS.iter().enumerate() {
                    for (y, &yaw) in VIEW_YAWS_DEG.iter().enumerate() {
                        jobs.push((model, ori, Cell { i, j }, yaw, (model * 100 + v * 10 + y) as u64));
                    }
                }
            }
        }
        let refs = jobs
            .into_par_iter()
            .filter_map(|(model, ori, cell, yaw, seed)| {
                let m = &db.models[model];
                let c = grid.centre(cell);
                let placed = Placed { name: m.name.clone(), model, pose: m.pose(ori, yaw.to_radians(), [c.x, c.y], 0.0), cell, orientation: ori, on: None };
                // A small table patch around the object is enough for the plane fit.
                let world = World::new(db, &[placed], [0.18, 0.18], c, SensorConfig::default().table_colour);
                let cloud = capture(&world, &camera, &SensorConfig { seed, ..SensorConfig::default() });
                let bu = segment_cloud(&cloud, &pose, &grid, &BottomUpParams::default()).ok()?;
                let seg = bu.segments.iter().max_by_key(|s| s.points.len())?;
                Some(Reference { model, desc: describe(seg, pose.translation, &params) })
            })
            .collect();
        Library { refs, n_models: db.models.len(), params }
    }

    /// `build`, cached on disk under the temporary directory keyed by a hash of the model
    /// database and the parameters, so later processes skip the rendering.
    pub fn cached(db: &ModelDb, db_text: &str, params: RecognitionParams) -> Library {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        (db_text, format!("{params:?}{VIEW_CELLS:?}{VIEW_YAWS_DEG:?}"), env!("CARGO_PKG_VERSION")).hash(&mut h);
        let path = std::env::temp_dir().join(format!("causeway-references-{:016x}.json", h.finish()));
        let from_disk = std::fs::read(&path).ok().and_then(|b| serde_json::from_slice::<Vec<CachedRef>>(&b).ok());
        if let Some(refs) = from_disk.filter(|r| !r.is_empty() && r.iter().all(|c| c.model < db.models.len() && c.fpfh.len() == 3 * BINS)) {
            let refs = refs
                .into_iter()
                .map(|c| {
                    let mut fpfh = [0.0; 3 * BINS];
                    fpfh.copy_from_slice(&c.fpfh);
                    Reference { model: c.model, desc: Descriptor { extents: c.extents, grey_mean: c.grey[0], grey_median: c.grey[1], fpfh } }
                })
                .collect();
            return Library { refs, n_models: db.models.len(), params };
        }
        let lib = Library::build(db, params);
        let cache: Vec<CachedRef> = lib.refs.iter().map(|r| CachedRef { model: r.model, extents: r.desc.extents, grey: [r.desc.grey_mean, r.desc.grey_median], fpfh: r.desc.fpfh.to_vec() }).collect();
        // A failed write only costs the next process a rebuild.
        let _ = serde_json::to_vec(&cache).map(|bytes| std::fs::write(&path, bytes));
        lib
    }

    /// The best model for a descriptor and its confidence.
    pub fn recognize(&self, d: &Descriptor) -> Recognition {
        let mut best = vec![f32::INFINITY; self.n_models];
        for r in &self.refs {
            best[r.model] = best[r.model].min(distance(d, &r.desc, &self.params));
        }
        let (model, &dmin) = best.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1)).expect("models");
        let total: f32 = best.iter().map(|x| (-(x - dmin) / 2.0).exp()).sum();
        Recognition { model, confidence: 1.0 / total }
    }

    pub fn len(&self) -> usize {
        self.refs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.refs.is_empty()
    }
}
