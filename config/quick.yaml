# CI scale: every rule end to end in minutes. Use with
#   snakemake --configfile config/quick.yaml --cores 2 all
# Keys not given here keep their values from config/config.yaml.

swimmer:
  body_subdivisions: 1
  flagellum_points_per_band: 6
  flagellum_bands: 11
  flagellum_cap_rings: 1

free_swimming:
  beats: 1
  steps_per_beat: 8

phase_planes:
  thetas_per_job: 2  # 3 angles: a chunk of two and one of one
  n_phases: 4
  contact_gap: 0.001
  trajectory_duration: 20.0
  trajectory_step: 0.1
  planes:
    puller:
      title: "Puller (Fig. 6a)"
      mode: puller
      body_volume_factor: 1.0
      h: {start: 0.6, stop: 2.0, points: 3}
      theta_over_pi: {start: 0.3, stop: 0.7, points: 3}
      starts: [[0.4, 1.9], [0.6, 1.9]]
    puller_zoom:
      title: "Puller near the wall (Fig. 6b)"
      mode: puller
      body_volume_factor: 1.0
      h: {start: 0.6, stop: 1.2, points: 3}
      theta_over_pi: {start: 0.4, stop: 0.6, points: 3}
      starts: [[0.45, 1.1]]
    pusher:
      title: "Pusher (Fig. 7)"
      mode: pusher
      body_volume_factor: 1.0
      h: {start: 0.6, stop: 2.0, points: 3}
      theta_over_pi: {start: 0.3, stop: 0.7, points: 3}
      starts: [[0.4, 1.9], [0.6, 1.9]]
    reduced_puller:
      title: "Puller, body volume / 100 (§3.4)"
      mode: puller
      body_volume_factor: 0.01
      h: {start: 0.6, stop: 2.0, points: 3}
      theta_over_pi: {start: 0.3, stop: 0.7, points: 3}
      starts: [[0.4, 1.9]]
    reduced_pusher:
      title: "Pusher, body volume / 100 (§3.4)"
      mode: pusher
      body_volume_factor: 0.01
      h: {start: 0.6, stop: 2.0, points: 3}
      theta_over_pi: {start: 0.3, stop: 0.7, points: 3}
      starts: [[0.4, 1.9]]

long_time:
  steps_per_beat: 6
  checkpoint_beats: 1
  runs:
    puller_parallel: {mode: puller, theta_over_pi: 0.5, h: 0.6, beats: 1, wall_force: 10000.0}
    pusher_parallel: {mode: pusher, theta_over_pi: 0.5, h: 0.6, beats: 1, wall_force: 10000.0}
    pusher_parallel_weak: {mode: pusher, theta_over_pi: 0.5, h: 0.6, beats: 1, wall_force: 100.0}
    collision: {mode: puller, theta_over_pi: 0.2, h: 1.03, beats: 4, wall_force: 0.0}
    collision_steep: {mode: puller, theta_over_pi: 0.2, h: 1.1, beats: 1, wall_force: 0.0}
    deflection_passive: {mode: puller, theta_over_pi: 0.5, h: 0.6, beats: 1, wall_force: 0.0}
    deflection_tip_first: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 1, wall_force: 10000.0}
    pusher_no_force: {mode: pusher, theta_over_pi: 0.5, h: 0.6, beats: 1, wall_force: 0.0}
    pusher_arriving: {mode: pusher, theta_over_pi: 0.55, h: 0.8, beats: 1.5, wall_force: 10000.0}
    pusher_arriving_half_beat: {mode: pusher, theta_over_pi: 0.55, h: 0.8, start_phase: 0.5, beats: 0.5,
                                wall_force: 10000.0}
    pusher_arriving_half_step: {mode: pusher, theta_over_pi: 0.55, h: 0.8, beats: 1.5, wall_force: 10000.0,
                                steps_per_beat: 12}
    pusher_no_force_reduced: {mode: pusher, theta_over_pi: 0.5, h: 0.6, body_volume_factor: 0.01, beats: 1,
                              wall_force: 0.0}
    pusher_force_reduced: {mode: pusher, theta_over_pi: 0.5, h: 0.6, body_volume_factor: 0.01, beats: 1,
                           wall_force: 10000.0}
    alignment_tip_roll10_default_force: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                         beats: 1.5, wall_force: 10000.0}
    alignment_tip_roll10_default_force_half_step: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                                   beats: 1.5, wall_force: 10000.0, steps_per_beat: 12}
    alignment_tip_roll10_default_force_quarter_step: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                                      beats: 1.5, wall_force: 10000.0, steps_per_beat: 24}
    alignment_tip_roll10_default_passive: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                           beats: 0.25, wall_force: 0.0}
    alignment_tip_roll10_reduced_force: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                         body_volume_factor: 0.01, beats: 0.25, wall_force: 10000.0}
    alignment_tip_roll10_reduced_passive: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                           body_volume_factor: 0.01, beats: 0.25, wall_force: 0.0}
    alignment_tip_roll25_default_force: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.25,
                                         beats: 0.25, wall_force: 10000.0}
    alignment_tip_roll25_default_passive: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.25,
                                           beats: 0.25, wall_force: 0.0}
    alignment_tip_roll25_reduced_force: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.25,
                                         body_volume_factor: 0.01, beats: 0.25, wall_force: 10000.0}
    alignment_tip_roll25_reduced_passive: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.25,
                                           body_volume_factor: 0.01, beats: 0.25, wall_force: 0.0}
    alignment_parallel_roll10_default_force: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.1,
                                              beats: 1, wall_force: 10000.0}
    alignment_parallel_roll10_default_passive: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.1,
                                                beats: 1, wall_force: 0.0}
    alignment_parallel_roll10_reduced_force: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.1,
                                              body_volume_factor: 0.01, beats: 1, wall_force: 10000.0}
    alignment_parallel_roll10_reduced_passive: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.1,
                                                body_volume_factor: 0.01, beats: 1, wall_force: 0.0}
    alignment_parallel_roll25_default_force: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.25,
                                              beats: 0.25, wall_force: 10000.0}
    alignment_parallel_roll25_default_passive: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.25,
                                                beats: 0.25, wall_force: 0.0}
    alignment_parallel_roll25_reduced_force: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.25,
                                              body_volume_factor: 0.01, beats: 0.25, wall_force: 10000.0}
    alignment_parallel_roll25_reduced_passive: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.25,
                                                body_volume_factor: 0.01, beats: 0.25, wall_force: 0.0}
  alignment_rates:
    theta_over_pi: [0.35, 0.5]
    h: [0.8, 1.4]

sweeps:
  body_length_repulsive:
    values: [0.7, 1.7]
    run: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 1, wall_force: 10000.0}
  body_length_passive:
    values: [0.7, 1.7]
    run: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 1, wall_force: 0.0}
  aspect_ratio:
    values: [2.0, 5.0]
    run: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 1, wall_force: 10000.0}
  wall_force:
    values: [1000.0, 10000.0]
    run: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 1, wall_force: 10000.0}

video:
  population: 6
  degraded_population: 3
  cells_per_job: 4  # two batches of the default condition, one uneven

population_runs:
  cells: 3  # cell_000 bends too tightly: the quick run builds a row of each kind
  approach: {theta_over_pi: 0.35, start_gap: 0.1, beats: 1.5, steps_per_beat: 8}
  mesh:
    band_length_per_bend_radius: 3.0
    swimming_speed_tolerance: null  # coarse bands, unchecked
    min_bend_radius_per_flagellum_radius: 1.5
    max_bands: 40
    base_gaps: [0.01, 0.02, 0.03, 0.04, 0.05]
    clearance_phases: 8

validation:
  convergence_subdivisions: [1, 2, 3]
  tube_resolutions:
    - [6, 25, 1]
    - [12, 49, 3]
  near_contact:
    configurations:  # those of config.yaml, which the manuscript reads
      - {mode: puller, theta_over_pi: 0.5, gap: 0.005}
      - {mode: puller, theta_over_pi: 0.35, gap: 0.005}
      - {mode: pusher, theta_over_pi: 0.5, gap: 0.003}
      - {mode: puller, theta_over_pi: 0.35, roll_over_pi: 0.1, gap: 0.005}  # where the rolled runs touch
      - {mode: puller, theta_over_pi: 0.35, gap: 0.5}
      - {mode: pusher, theta_over_pi: 0.48, gap: 0.1}
    flagellum_meshes: [[6, 11, 1], [8, 15, 1], [10, 19, 1]]
    refined_quadrature: {near_factor: 2.0, max_depth: 9}
    n_phases: 2

figures:
  dpi: 100
