# Paper fidelity (the default): reproduces Walker et al. (2019).
# Every key is described in workflow/schemas/config.schema.yaml.

swimmer:
  body_length: 1.1
  body_diameter: 0.35
  flagellum_length: 1.3
  flagellum_diameter: 0.03
  flagellum_base_gap: 0.01
  body_subdivisions: 2
  flagellum_points_per_band: 6
  flagellum_bands: 25
  flagellum_cap_rings: 1

beat:
  amplitude: 0.18
  wavelength: 1.3
  frequency: 2.8
  mode: puller

free_swimming:
  beats: 4
  steps_per_beat: 40
  movie_fps: 20

drag_difference:
  h: [0.6, 0.8, 1.0, 1.2]
  theta_over_pi: [0.2, 0.3, 0.4, 0.5]
  body_lengths: [0.11, 0.44, 0.77, 1.1]
  body_length_theta_over_pi: 0.4
  elements: [curved, flat]

phase_planes:
  thetas_per_job: 7  # three jobs a plane; 1 on a cluster
  n_phases: 16
  contact_gap: 0.001
  trajectory_duration: 200.0
  trajectory_step: 0.05
  planes:
    puller:
      title: "Puller (Fig. 6a)"
      mode: puller
      body_volume_factor: 1.0
      h: {start: 0.3, stop: 3.0, points: 19}
      theta_over_pi: {start: 0.0, stop: 1.0, points: 21}
      starts: [[0.1, 2.9], [0.2, 2.9], [0.3, 2.9], [0.4, 2.9], [0.45, 2.9], [0.47, 2.9], [0.48, 2.9],
               [0.49, 2.9], [0.5, 2.9], [0.55, 2.9], [0.6, 2.9], [0.7, 2.9], [0.8, 2.9], [0.9, 2.9],
               [0.5, 0.45], [0.55, 0.6], [0.6, 0.8], [0.65, 1.0], [0.7, 1.2], [0.45, 0.7]]
    puller_zoom:
      title: "Puller near the wall (Fig. 6b)"
      mode: puller
      body_volume_factor: 1.0
      h: {start: 0.3, stop: 1.2, points: 19}
      theta_over_pi: {start: 0.25, stop: 0.75, points: 21}
      starts: [[0.3, 1.15], [0.35, 1.15], [0.4, 1.15], [0.45, 1.15], [0.48, 1.15], [0.5, 1.15],
               [0.52, 1.15], [0.55, 1.15], [0.45, 0.6], [0.48, 0.45], [0.5, 0.42], [0.52, 0.5]]
    pusher:
      title: "Pusher (Fig. 7)"
      mode: pusher
      body_volume_factor: 1.0
      h: {start: 0.3, stop: 3.0, points: 19}
      theta_over_pi: {start: 0.0, stop: 1.0, points: 21}
      starts: [[0.1, 2.9], [0.2, 2.9], [0.3, 2.9], [0.4, 2.9], [0.45, 2.9], [0.5, 2.9], [0.55, 2.9],
               [0.6, 2.9], [0.7, 2.9], [0.8, 2.9], [0.9, 2.9], [0.4, 1.0], [0.6, 1.0], [0.35, 1.5],
               [0.65, 1.5], [0.45, 0.8], [0.55, 0.8]]
    reduced_puller:
      title: "Puller, body volume / 100 (§3.4)"
      mode: puller
      body_volume_factor: 0.01
      h: {start: 0.1, stop: 1.9, points: 19}
      theta_over_pi: {start: 0.0, stop: 1.0, points: 21}
      starts: [[0.2, 1.85], [0.3, 1.85], [0.4, 1.85], [0.5, 1.85], [0.6, 1.85], [0.7, 1.85], [0.8, 1.85],
               [0.9, 1.85], [0.5, 0.5], [0.6, 0.6], [0.7, 0.4], [0.45, 0.9]]
    reduced_pusher:
      title: "Pusher, body volume / 100 (§3.4)"
      mode: pusher
      body_volume_factor: 0.01
      h: {start: 0.1, stop: 1.9, points: 19}
      theta_over_pi: {start: 0.0, stop: 1.0, points: 21}
      starts: [[0.2, 1.85], [0.3, 1.85], [0.4, 1.85], [0.5, 1.85], [0.6, 1.85], [0.7, 1.85], [0.8, 1.85],
               [0.9, 1.85], [0.4, 1.0], [0.6, 1.0], [0.5, 0.6], [0.75, 0.5]]

long_time:
  steps_per_beat: 20
  checkpoint_beats: 2
  runs:
    puller_parallel: {mode: puller, theta_over_pi: 0.5, h: 0.25, beats: 40, wall_force: 10000.0}
    pusher_parallel: {mode: pusher, theta_over_pi: 0.5, h: 0.4, beats: 160, wall_force: 10000.0}
    pusher_parallel_weak: {mode: pusher, theta_over_pi: 0.5, h: 0.4, beats: 80, wall_force: 100.0}
    collision: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 40, wall_force: 0.0}
    collision_steep: {mode: puller, theta_over_pi: 0.2, h: 1.6, beats: 30, wall_force: 0.0}
    deflection_passive: {mode: puller, theta_over_pi: 0.5, h: 0.6, beats: 40, wall_force: 0.0}
    deflection_tip_first: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 160, wall_force: 10000.0}
    # the pusher near the wall (§3.4-3.5): without the force, and arriving from further out with
    # it, at two start phases; the same at half the step for its first 20 beats
    pusher_no_force: {mode: pusher, theta_over_pi: 0.5, h: 0.5, beats: 150, wall_force: 0.0}
    pusher_arriving: {mode: pusher, theta_over_pi: 0.55, h: 0.8, beats: 200, wall_force: 10000.0}
    pusher_arriving_half_beat: {mode: pusher, theta_over_pi: 0.55, h: 0.8, start_phase: 0.5, beats: 200,
                                wall_force: 10000.0}
    pusher_arriving_half_step: {mode: pusher, theta_over_pi: 0.55, h: 0.8, beats: 20, wall_force: 10000.0,
                                steps_per_beat: 40}
    # the pusher of 1/100 the body volume from the start of pusher_no_force, without and with the force
    pusher_no_force_reduced: {mode: pusher, theta_over_pi: 0.5, h: 0.5, body_volume_factor: 0.01, beats: 150,
                              wall_force: 0.0}
    pusher_force_reduced: {mode: pusher, theta_over_pi: 0.5, h: 0.5, body_volume_factor: 0.01, beats: 150,
                           wall_force: 10000.0}
    # beat-plane alignment (§3.2): tip first and parallel, roll 0.1π and 0.25π, default body and
    # 1/100 of its volume, with and without the force; one of them at half and a quarter of the step
    alignment_tip_roll10_default_force: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                         beats: 60, wall_force: 10000.0}
    alignment_tip_roll10_default_passive: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                           beats: 60, wall_force: 0.0}
    alignment_tip_roll10_default_force_half_step: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                                   beats: 60, wall_force: 10000.0, steps_per_beat: 40}
    alignment_tip_roll10_default_force_quarter_step: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                                      beats: 60, wall_force: 10000.0, steps_per_beat: 80}
    alignment_tip_roll10_reduced_force: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                         body_volume_factor: 0.01, beats: 60, wall_force: 10000.0}
    alignment_tip_roll10_reduced_passive: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.1,
                                           body_volume_factor: 0.01, beats: 60, wall_force: 0.0}
    alignment_tip_roll25_default_force: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.25,
                                         beats: 60, wall_force: 10000.0}
    alignment_tip_roll25_default_passive: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.25,
                                           beats: 60, wall_force: 0.0}
    alignment_tip_roll25_reduced_force: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.25,
                                         body_volume_factor: 0.01, beats: 60, wall_force: 10000.0}
    alignment_tip_roll25_reduced_passive: {mode: puller, theta_over_pi: 0.35, h: 1.4, roll_over_pi: 0.25,
                                           body_volume_factor: 0.01, beats: 60, wall_force: 0.0}
    alignment_parallel_roll10_default_force: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.1,
                                              beats: 60, wall_force: 10000.0}
    alignment_parallel_roll10_default_passive: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.1,
                                                beats: 60, wall_force: 0.0}
    alignment_parallel_roll10_reduced_force: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.1,
                                              body_volume_factor: 0.01, beats: 60, wall_force: 10000.0}
    alignment_parallel_roll10_reduced_passive: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.1,
                                                body_volume_factor: 0.01, beats: 60, wall_force: 0.0}
    alignment_parallel_roll25_default_force: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.25,
                                              beats: 60, wall_force: 10000.0}
    alignment_parallel_roll25_default_passive: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.25,
                                                beats: 60, wall_force: 0.0}
    alignment_parallel_roll25_reduced_force: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.25,
                                              body_volume_factor: 0.01, beats: 60, wall_force: 10000.0}
    alignment_parallel_roll25_reduced_passive: {mode: puller, theta_over_pi: 0.5, h: 0.8, roll_over_pi: 0.25,
                                                body_volume_factor: 0.01, beats: 60, wall_force: 0.0}
  trajectory_figure: [puller_parallel, deflection_tip_first, pusher_parallel]
  pusher_figure: [pusher_no_force, pusher_arriving, pusher_arriving_half_beat, pusher_arriving_half_step,
                  pusher_parallel, pusher_no_force_reduced, pusher_force_reduced]
  step_check:
    - {production: pusher_arriving, refined: pusher_arriving_half_step}
    - {production: alignment_tip_roll10_default_force, refined: alignment_tip_roll10_default_force_half_step,
       finest: alignment_tip_roll10_default_force_quarter_step}
  alignment_figure: [
    alignment_tip_roll10_default_force,
    alignment_tip_roll10_default_passive,
    alignment_tip_roll10_reduced_force,
    alignment_tip_roll10_reduced_passive,
    alignment_tip_roll25_default_force,
    alignment_tip_roll25_default_passive,
    alignment_tip_roll25_reduced_force,
    alignment_tip_roll25_reduced_passive,
    alignment_parallel_roll10_default_force,
    alignment_parallel_roll10_default_passive,
    alignment_parallel_roll10_reduced_force,
    alignment_parallel_roll10_reduced_passive,
    alignment_parallel_roll25_default_force,
    alignment_parallel_roll25_default_passive,
    alignment_parallel_roll25_reduced_force,
    alignment_parallel_roll25_reduced_passive,
  ]
  alignment_rates:
    runs: [alignment_tip_roll10_default_force, alignment_tip_roll10_reduced_force]
    theta_over_pi: [0.3, 0.35, 0.4, 0.45, 0.5]
    h: [0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.4, 1.7, 2.0]
  movies: [collision, deflection_passive, puller_parallel, pusher_parallel]
  movie_fps: 20

sweeps:
  body_length_repulsive:
    parameter: body_length
    values: [0.7, 0.9, 1.1, 1.3, 1.5, 1.7]
    run: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 60, wall_force: 10000.0}
    plot: path
  body_length_passive:
    parameter: body_length
    values: [0.7, 0.9, 1.1, 1.3, 1.5, 1.7]
    run: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 60, wall_force: 0.0}
    plot: angle
  aspect_ratio:
    parameter: aspect_ratio
    values: [2.0, 3.0, 4.0, 5.0]
    run: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 60, wall_force: 10000.0}
    plot: path
  wall_force:
    parameter: wall_force
    values: [1000.0, 3000.0, 10000.0, 30000.0]
    run: {mode: puller, theta_over_pi: 0.35, h: 1.4, beats: 60, wall_force: 10000.0}
    plot: path

video:
  seed: 2019
  population: 126
  degraded_population: 40
  conditions:
    default: {}
    low_snr: {photons_per_level: 5.0, read_noise: 3.0}
    defocus: {defocus: 0.5}
  bulk_montage_frames: 6
  bulk_um_per_px: 0.5  # the montage's lower magnification
  # the cells the video figures show: Fig. 1's frames and montage, Fig. 4's spectrum and model beat
  figure_cells: {confined: [cell_000, cell_001], bulk: cell_002, sample: cell_000}
  cells_per_job: 10

# Your own videos, tracked like the synthetic ones: each entry
#   - {name: my_cell, path: data/my_cell.avi, fps: 200, um_per_px: 0.1, condition: wild type}
videos: []

# Each tracked cell simulated as itself (README: the population's boundary behaviour): the
# first `cells` of the default-condition population and every video above, each from the
# same tip-first start a given gap from the wall, without a surface force.
population_runs:
  cells: 4  # the paper run's sample (README); population_sample.yaml runs 32, population_all.yaml all 126
  approach: {theta_over_pi: 0.35, start_gap: 0.5, beats: 60, steps_per_beat: 20}
  mesh:
    band_length_per_bend_radius: 0.75
    swimming_speed_tolerance: 0.004  # the mesh within about 1 % of the converged swimming speed
    speed_phases: 8
    max_element_aspect: 2.0  # points around the rings raised where the bands would make slivers
    min_bend_radius_per_flagellum_radius: 1.1
    max_bands: 200
    base_gaps: [0.01, 0.02, 0.03, 0.04, 0.05]
    clearance_phases: 32

validation:
  body_subdivisions: 2
  convergence_subdivisions: [1, 2, 3, 4]
  tube_resolutions:
    - [6, 25, 1]
    - [12, 49, 3]
    - [24, 97, 7]
  slender_spheroid_resolutions:  # [rings, points per ring]; 16 x 6 is within 1 % at aspect 43
    - [16, 6]
    - [48, 8]
  # the beat-averaged (ḣ, θ̇, ψ̇) just above contact, on finer flagellum meshes and a finer near-wall quadrature
  near_contact:
    configurations:
      - {mode: puller, theta_over_pi: 0.5, gap: 0.005}
      - {mode: puller, theta_over_pi: 0.35, gap: 0.005}
      - {mode: pusher, theta_over_pi: 0.5, gap: 0.003}
      - {mode: puller, theta_over_pi: 0.35, roll_over_pi: 0.1, gap: 0.005}  # where the rolled runs touch
      - {mode: puller, theta_over_pi: 0.35, gap: 0.5}
      - {mode: pusher, theta_over_pi: 0.48, gap: 0.1}  # where the pusher runs pass closest
    flagellum_meshes: [[6, 25, 1], [12, 49, 2], [18, 73, 3], [24, 97, 4], [30, 121, 5]]
    refined_quadrature: {near_factor: 2.0, max_depth: 9, far_factor: 8.0, joint_factor: 16.0, image_far_factor: 16.0}
    n_phases: 8
    refine_below_gap: 0.05  # the phases that nearly touch; the others on the first three meshes
    tolerance: 0.01

figures:
  dpi: 300
  configuration: {h: 0.6, theta_over_pi: 0.4}
