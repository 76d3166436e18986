// The plans the Plan mode shows, computed by the core's plan() (`api`, the whole module):
// the plan itself, the same poses at the two comparison distances (with the station's
// direction kept) and the curves of the plot. Pure, with no DOM: planner.js runs it on the
// page for an ordinary plan and worker.js for a large one (more than LARGE_PLAN poses),
// so that the page keeps answering while thousands of poses are planned.

/** Above this many poses the plan is computed in the worker. */
export const LARGE_PLAN = 1000;

/** The numbers of poses the plot shows: every one up to 60, then 60 spread to `hi`. */
function poseAxis(lo, hi) {
  if (hi - lo <= 60) return Array.from({ length: hi - lo + 1 }, (_, i) => lo + i);
  return [...new Set(Array.from({ length: 61 }, (_, i) => Math.round(lo * (hi / lo) ** (i / 60))))];
}

/**
 * `{ main, distances, plans, curves }` for the plan params `p` and the comparison
 * distances `[near, far]` (metres); `plans` and `curves` are empty when the plan is
 * refused (its problems are in `main`).
 */
export function computePlans(api, p, [near, far]) {
  const main = api.plan(p);
  // Where the station stands (as given, or the data's station seen from its reflectors):
  // the comparisons keep its direction at their own distances.
  const distances = [near, main.station_distance_m ?? p.survey.distance_m, far];
  if (main.problems.length) return { main, distances, plans: [], curves: [] };
  const { station_enh: _, ...survey } = p.survey;
  const at = (d, extra = {}) => api.plan({ ...p, survey: { ...survey, distance_m: d }, view_deg: main.view_deg, elevation_deg: main.elevation_deg, ...extra });
  // The poses each distance needs, and the curves up to about twice the most of them.
  const plans = distances.map((d, i) => (i === 1 ? main : at(d, { poses: main.poses })));
  const needed = plans.map((x) => x.poses_needed);
  const most = Math.max(main.poses, ...needed.filter((n) => n !== null), 12);
  const axis = poseAxis(main.minimum_poses, Math.min(2000, Math.ceil(most * 1.6)));
  const curves = distances.map((d) => at(d, { poses: 12, curve_poses: axis }).curve);
  return { main, distances, plans, curves };
}
