// wmr-asmc -- a path of waypoints without time (x, y[, heading][, speed] in a
// path CSV), smoothed and timed as a robot can drive it (issue 24):
//
//  1. The waypoints are joined by a natural cubic spline in their cumulative
//     chord length u (x(u), y(u) both C2), through every waypoint. At a
//     waypoint with a heading h the spline is clamped to (x', y') = (cos h,
//     sin h) (u is close to arc length): the path is split there into pieces,
//     each C2 inside, C1 at the heading's waypoint (the curvature may jump
//     there; step 5's spline in time makes the reference C2 regardless).
//  2. The curve is sampled every 5 mm of u (at most 200,000 samples); at each
//     sample the speed is capped by --path-speed, by the waypoint's own speed
//     (the speed column, at the waypoints that give one), and by the lateral
//     acceleration: v^2 |kappa| <= --path-accel.
//  3. A forward and a backward pass bound the tangential acceleration by
//     --path-accel (v_{k+1}^2 <= v_k^2 + 2 a ds, both ways), starting and ending
//     at rest: the classic time-optimal profile under these bounds (the
//     "velocity-limit curve" of Bobrow, Dubowsky and Gibson 1985, with the two
//     passes of Slotine and Yang 1989). Where the curvature is high the target
//     slows; at a cusp it stops.
//  4. The times follow from v: dt = 2 ds / (v_k + v_{k+1}) (exact for constant
//     acceleration between samples).
//  5. The timed samples, thinned to one per 10 ms, become an ordinary t, x, y
//     path: the same natural cubic spline in time as a t, x, y file, so the
//     reference p_D(t) is C2 in time. The profile's acceleration steps (a
//     trapezoid's corners) become the spline's smooth transitions over one
//     10 ms sample; the bounds hold at the samples and are exceeded between them
//     by the spline's interpolation only (measured in tests/tools/test_waypoints.cpp).
//  After the last waypoint the target rests there. A closed path (the last
//  waypoint equal to the first) is driven once around.
//
// Both bounds apply separately (tangential and lateral each at most a), not as
// a friction circle: simple to state, and each is at most a.
#pragma once

#include <memory>
#include <string>

#include "wmr/io/error.hpp"
#include "wmr/tools/path_file.hpp"

namespace wmr {

/// The timed samples of `w` (w.waypoints, at least 2 points) under speed
/// `v_max` (m/s) and acceleration `a_max` (m/s^2), both positive and finite.
/// `where` names the file in a refusal.
Result<PathSamples> time_waypoints(const PathSamples& w, double v_max, double a_max, const std::string& where);

/// The path of --traj file:PATH as it runs: a t, x, y file's samples as read
/// (load_path_cached), or a waypoint file's timed samples (time_waypoints),
/// each computed once per process for a file and limits (thread-safe).
Result<std::shared_ptr<const PathSamples>> load_timed_path(const std::string& path, double v_max, double a_max);

}  // namespace wmr
