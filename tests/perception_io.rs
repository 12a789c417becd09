//! Cloud files round-trip, and bad input is reported with the file and the problem.

use causeway::perception::{Cloud, ModelDb, Scene, io, session::simulate_frame};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join("causeway-io-tests");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn frame() -> Cloud {
    let db = ModelDb::builtin();
    let (scene, placed) = Scene::load(Path::new("scenes/instance2.toml"), &db).unwrap();
    simulate_frame(&db, &scene, &placed, 1)
}

fn same(a: &Cloud, b: &Cloud) {
    assert_eq!((a.width, a.height), (b.width, b.height));
    assert_eq!(a.colours, b.colours);
    for (p, q) in a.points.iter().zip(&b.points) {
        assert!(p.iter().zip(q).all(|(x, y)| x == y || (x.is_nan() && y.is_nan())), "{p:?} vs {q:?}");
    }
}

#[test]
fn pcd_and_ply_round_trips_keep_the_organised_frame() {
    let cloud = frame();
    for (name, binary) in [("f.pcd", true), ("a.pcd", false), ("f.ply", true), ("a.ply", false)] {
        let path = tmp(name);
        if name.ends_with(".pcd") {
            io::write_pcd(&path, &cloud, binary).unwrap();
        } else {
            io::write_ply(&path, &cloud, binary).unwrap();
        }
        same(&cloud, &io::read_cloud(&path).unwrap());
    }
}

#[test]
fn bad_clouds_are_errors_naming_the_file() {
    let cloud = frame();
    let good = tmp("good.pcd");
    io::write_pcd(&good, &cloud, true).unwrap();
    let bytes = std::fs::read(&good).unwrap();
    let truncated = tmp("truncated.pcd");
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).unwrap();
    let msg = io::read_cloud(&truncated).unwrap_err().to_string();
    assert!(msg.contains("truncated.pcd"), "{msg}");

    let garbage = tmp("garbage.pcd");
    std::fs::write(&garbage, "VERSION 0.7\nFIELDS x y\nnonsense\n").unwrap();
    assert!(io::read_cloud(&garbage).unwrap_err().to_string().contains("garbage.pcd"));

    let ply = tmp("bad.ply");
    std::fs::write(&ply, "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n0 0 1 1 2 3\n0 zz 1 1 2 3\n").unwrap();
    let msg = io::read_cloud(&ply).unwrap_err().to_string();
    assert!(msg.contains("bad.ply: line 12, column 2"), "{msg}");

    let mut half_nan = cloud.clone();
    half_nan.points[5] = [f32::NAN, 0.0, 1.0];
    let nan = tmp("nan.ply");
    io::write_ply(&nan, &half_nan, true).unwrap();
    assert!(io::read_cloud(&nan).unwrap_err().to_string().contains("NaN"));
}

#[test]
fn a_cloud_without_a_table_is_an_error() {
    let (db, lib) = causeway::perception::session::builtin();
    let (scene, _) = Scene::load(Path::new("scenes/instance2.toml"), &db).unwrap();
    // A wall facing the camera: no horizontal plane.
    let points: Vec<[f32; 3]> = (0..640 * 480).map(|i| [(i % 640) as f32 * 0.001, (i / 640) as f32 * 0.001, 1.0]).collect();
    let wall = Cloud { width: 640, height: 480, colours: vec![[9; 3]; points.len()], points };
    let err = causeway::perception::Perception::from_cloud(db, lib, &scene, &wall, "wall.pcd").err().unwrap().to_string();
    assert!(err.contains("wall.pcd") && err.contains("no table"), "{err}");
}

#[test]
fn bad_scene_files_are_located() {
    let db = ModelDb::builtin();
    let path = tmp("bad-scene.toml");
    std::fs::write(&path, "[grid]\ncols = 5\nrows = 3\ncell = \"wide\"\n").unwrap();
    let msg = Scene::load(&path, &db).unwrap_err().to_string();
    assert!(msg.contains("bad-scene.toml: line 4"), "{msg}");
    std::fs::write(&path, "[grid]\ncols = 5\nrows = 3\ncell = 0.15\n[[object]]\nname = \"a\"\nmodel = \"X9\"\ncell = \"loc_0x0\"\norientation = \"vert\"\n").unwrap();
    let msg = Scene::load(&path, &db).unwrap_err().to_string();
    assert!(msg.contains("bad-scene.toml") && msg.contains("unknown model `X9`"), "{msg}");
}
