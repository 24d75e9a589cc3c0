//! Paths through the public API: joins, cycles and Hobby's splines through their nodes.

use dq::algebra::{Vec2, Vec3};
use dq::render::*;

#[test]
fn concat_and_close_keep_the_join_invariant() {
    let a = Path2::point(Vec2::new(0.0, 0.0));
    let b = Path2::from_nodes(vec![Vec2::new(1.0, 0.0), Vec2::new(2.0, 1.0)], Join::Smooth);
    let p = a.concat_join(b, Join::Straight);
    assert_eq!(p.nodes.len(), 3);
    assert_eq!(p.joins, vec![Join::Straight, Join::Smooth]);
    let c = p.clone().close(Join::Smooth);
    assert!(c.cyclic);
    assert_eq!(c.joins.len(), c.nodes.len());
    // Joining a cyclic path onto another drops its closing join.
    let q = Path2::point(Vec2::new(5.0, 5.0)).concat_join(c, Join::Smooth);
    assert!(!q.cyclic);
    assert_eq!(q.joins.len(), q.nodes.len() - 1);
}

fn at(c: &Cubic3, t: f64) -> Vec3 {
    let s = 1.0 - t;
    c[0] * (s * s * s) + c[1] * (3.0 * s * s * t) + c[2] * (3.0 * s * t * t) + c[3] * (t * t * t)
}

#[test]
fn hobby_splines_pass_through_their_nodes() {
    let nodes = vec![
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(1.0, 0.5, 0.3),
        Vec3::new(2.0, -0.5, 1.0),
        Vec3::new(2.5, 1.0, 0.0),
        Vec3::new(1.0, 2.0, -1.0),
    ];
    for cyclic in [false, true] {
        let mut p = Path3::from_nodes(nodes.clone(), Join::Smooth);
        if cyclic {
            p = p.close(Join::Smooth);
        }
        let cs = p.to_cubics();
        assert_eq!(cs.len(), p.segment_count());
        for (i, c) in cs.iter().enumerate() {
            assert!((at(c, 0.0) - nodes[i]).norm() < 1e-12);
            assert!((at(c, 1.0) - nodes[(i + 1) % nodes.len()]).norm() < 1e-12);
            // Smooth, not straight: control points leave the chord.
            let chord = nodes[(i + 1) % nodes.len()] - nodes[i];
            let off = (c[1] - nodes[i]).cross(chord).norm();
            assert!(off > 1e-6);
        }
    }
    // Mixed joins: the straight segment stays straight.
    let mixed = Path2::from_nodes(
        vec![Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0)],
        Join::Straight,
    )
    .concat_join(
        Path2::from_nodes(vec![Vec2::new(2.0, 1.0), Vec2::new(3.0, 0.0)], Join::Smooth),
        Join::Smooth,
    );
    let cs = mixed.to_cubics();
    assert_eq!(cs.len(), 3);
    assert!(cs[0][1].y.abs() < 1e-12 && cs[0][2].y.abs() < 1e-12);
    assert!((cs[2][3] - Vec2::new(3.0, 0.0)).norm() < 1e-12);
}
