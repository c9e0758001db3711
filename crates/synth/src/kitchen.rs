//! The kitchen: a tall cupboard (door handle and shelves up high), a counter with a low drawer
//! and a cutlery tray, and a table with four place settings. World frame in millimetres, z up,
//! the room spans x in [0, 4400], y in [0, 4000].
//!
//! Stations face different directions (cupboard +y, drawer +x, the seats all four), so the same
//! motion appears rotated in the world frame and only the shoulder frame makes them comparable.

use howmodels_core::trajectory::Point;

/// The objects of the table-setting task (class local names as in KnowRob).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Obj {
    /// The cupboard (door handle), acted on by OpeningADoor / ClosingADoor.
    Cupboard,
    /// The drawer (handle), acted on by OpeningADrawer / ClosingADrawer.
    Drawer,
    /// In the drawer.
    PlaceMat,
    /// In the drawer.
    Napkin,
    /// On the cupboard shelf, up high.
    Cup,
    /// On the cupboard shelf, up high.
    DinnerPlate,
    /// In the cutlery tray on the counter.
    SilverwarePiece,
}

impl Obj {
    /// The class local name written to objects.csv and ground_truth.csv.
    pub fn name(self) -> &'static str {
        match self {
            Obj::Cupboard => "Cupboard",
            Obj::Drawer => "Drawer",
            Obj::PlaceMat => "PlaceMat",
            Obj::Napkin => "Napkin",
            Obj::Cup => "Cup",
            Obj::DinnerPlate => "DinnerPlate",
            Obj::SilverwarePiece => "SilverwarePiece",
        }
    }
}

/// Where a person stands: floor position and facing direction (radians, 0 = +x, pi/2 = +y).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose2 {
    /// Floor position (x, y), mm.
    pub pos: [f64; 2],
    /// Facing direction, radians.
    pub yaw: f64,
}

impl Pose2 {
    /// The body-local point (x right, y forward, z up) in the world frame.
    pub fn to_world(&self, local: Point) -> Point {
        let (s, c) = self.yaw.sin_cos();
        // forward = (c, s), right = (s, -c)
        [self.pos[0] + local[0] * s + local[1] * c, self.pos[1] - local[0] * c + local[1] * s, local[2]]
    }

    /// The world point in body-local coordinates.
    pub fn to_local(&self, world: Point) -> Point {
        let (s, c) = self.yaw.sin_cos();
        let (dx, dy) = (world[0] - self.pos[0], world[1] - self.pos[1]);
        [dx * s - dy * c, dx * c + dy * s, world[2]]
    }

    /// The pose whose body-local point `local` (x, y) lies at world `(x, y)` of `world`.
    pub fn placing(world: Point, local: [f64; 2], yaw: f64) -> Pose2 {
        let origin = Pose2 { pos: [0.0, 0.0], yaw };
        let off = origin.to_world([local[0], local[1], 0.0]);
        Pose2 { pos: [world[0] - off[0], world[1] - off[1]], yaw }
    }
}

/// The fixed furniture.
#[derive(Clone, Debug)]
pub struct Kitchen {
    /// Cupboard: door hinge (vertical axis) at the left edge of the door, floor point.
    pub door_hinge: [f64; 2],
    /// Door width (hinge to handle), mm.
    pub door_width: f64,
    /// Door handle height, mm.
    pub handle_z: f64,
    /// Grasp height of objects on the shelf, mm.
    pub shelf_z: f64,
    /// Depth of the shelf objects behind the door plane, mm.
    pub shelf_depth: f64,
    /// Drawer handle (closed), world point.
    pub drawer_handle: Point,
    /// How far the drawer is pulled out, mm.
    pub drawer_pull: f64,
    /// Grasp height of the objects in the drawer, mm.
    pub drawer_content_z: f64,
    /// Cutlery holder on the rack above the counter, right of the drawer.
    pub tray: Point,
    /// Table centre (x, y), size (x, y) and surface height.
    pub table_centre: [f64; 2],
    /// Table size along x and y.
    pub table_size: [f64; 2],
    /// Table surface height.
    pub table_z: f64,
}

impl Default for Kitchen {
    fn default() -> Self {
        Kitchen {
            door_hinge: [950.0, 3600.0],
            door_width: 480.0,
            handle_z: 1280.0,
            shelf_z: 1500.0,
            shelf_depth: 180.0,
            drawer_handle: [3600.0, 1900.0, 650.0],
            drawer_pull: 270.0,
            drawer_content_z: 630.0,
            tray: [3420.0, 1180.0, 1120.0],
            table_centre: [1500.0, 1300.0],
            table_size: [1500.0, 900.0],
            table_z: 740.0,
        }
    }
}

impl Kitchen {
    /// Facing direction at the cupboard (+y).
    pub const CUPBOARD_YAW: f64 = std::f64::consts::FRAC_PI_2;
    /// Facing direction at the drawer (+x).
    pub const DRAWER_YAW: f64 = 0.0;

    /// The door handle with the door opened by `angle` radians (0 = closed). The door swings
    /// out of the cupboard (towards -y) around its left hinge.
    pub fn handle_at(&self, angle: f64) -> Point {
        let r = self.door_width - 40.0;
        [self.door_hinge[0] + r * angle.cos(), self.door_hinge[1] - r * angle.sin(), self.handle_z]
    }

    /// The drawer handle pulled out by `d` mm (towards -x).
    pub fn drawer_handle_at(&self, d: f64) -> Point {
        [self.drawer_handle[0] - d, self.drawer_handle[1], self.drawer_handle[2]]
    }

    /// The usual place of an object (before the per-episode jitter); `None` for furniture.
    pub fn home(&self, o: Obj) -> Option<Point> {
        let shelf_y = self.door_hinge[1] + self.shelf_depth;
        let dx = self.drawer_handle[0] - self.drawer_pull + 170.0;
        match o {
            Obj::Cup => Some([self.door_hinge[0] + 140.0, shelf_y, self.shelf_z]),
            Obj::DinnerPlate => Some([self.door_hinge[0] + 330.0, shelf_y, self.shelf_z + 20.0]),
            Obj::PlaceMat => Some([dx, self.drawer_handle[1] - 110.0, self.drawer_content_z]),
            Obj::Napkin => Some([dx, self.drawer_handle[1] + 110.0, self.drawer_content_z + 15.0]),
            Obj::SilverwarePiece => Some(self.tray),
            Obj::Cupboard | Obj::Drawer => None,
        }
    }

    /// The four place settings: where the person stands to set them, facing the table.
    pub fn seats(&self) -> [Pose2; 4] {
        let [cx, cy] = self.table_centre;
        let [sx, sy] = self.table_size;
        let gap = 280.0;
        use std::f64::consts::{FRAC_PI_2, PI};
        [
            Pose2 { pos: [cx, cy - sy / 2.0 - gap], yaw: FRAC_PI_2 },
            Pose2 { pos: [cx, cy + sy / 2.0 + gap], yaw: -FRAC_PI_2 },
            Pose2 { pos: [cx - sx / 2.0 - gap, cy], yaw: 0.0 },
            Pose2 { pos: [cx + sx / 2.0 + gap, cy], yaw: PI },
        ]
    }

    /// Does the straight floor path from `a` to `b` cross the table (inflated by `margin`)?
    /// Returns a detour corner if so.
    pub fn detour(&self, a: [f64; 2], b: [f64; 2], margin: f64) -> Option<[f64; 2]> {
        let [cx, cy] = self.table_centre;
        let hx = self.table_size[0] / 2.0 + margin;
        let hy = self.table_size[1] / 2.0 + margin;
        let inside = |p: [f64; 2]| (p[0] - cx).abs() < hx - 1.0 && (p[1] - cy).abs() < hy - 1.0;
        let crosses = (1..40).any(|k| {
            let t = k as f64 / 40.0;
            inside([a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t])
        });
        if !crosses {
            return None;
        }
        // The corner with the shortest detour.
        let corners = [[cx - hx, cy - hy], [cx + hx, cy - hy], [cx - hx, cy + hy], [cx + hx, cy + hy]];
        let d = |p: [f64; 2], q: [f64; 2]| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt();
        corners.into_iter().min_by(|p, q| (d(a, *p) + d(*p, b)).total_cmp(&(d(a, *q) + d(*q, b))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_world_round_trip() {
        let p = Pose2 { pos: [100.0, 200.0], yaw: 0.7 };
        let w = p.to_world([30.0, 40.0, 5.0]);
        let l = p.to_local(w);
        assert!((l[0] - 30.0).abs() < 1e-9 && (l[1] - 40.0).abs() < 1e-9 && l[2] == 5.0);
        // Facing +y, "right" is +x.
        let q = Pose2 { pos: [0.0, 0.0], yaw: std::f64::consts::FRAC_PI_2 };
        let r = q.to_world([1.0, 0.0, 0.0]);
        assert!((r[0] - 1.0).abs() < 1e-12 && r[1].abs() < 1e-12);
    }

    #[test]
    fn detour_around_the_table() {
        let k = Kitchen::default();
        let seats = k.seats();
        assert!(k.detour(seats[0].pos, seats[1].pos, 250.0).is_some());
        assert!(k.detour(seats[2].pos, [300.0, 3000.0], 250.0).is_none());
    }
}
