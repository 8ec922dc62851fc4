$schema: "https://json-schema.org/draft/2020-12/schema"
title: leishsim workflow configuration
description: >
  Configuration of the leishsim workflow. config/config.yaml reproduces the paper;
  config/quick.yaml overrides a few keys for a run of minutes. Lengths are in units
  of L = 10 µm. Unknown keys are errors.
type: object
additionalProperties: false
required: [swimmer, beat, free_swimming, drag_difference, phase_planes, long_time, sweeps, video, videos,
           population_runs, validation, figures]
properties:
  swimmer:
    description: Geometry and surface mesh of the virtual promastigote (the cell frame of workflow/leishsim/README.md).
    type: object
    additionalProperties: false
    required: [body_length, body_diameter, flagellum_length, flagellum_diameter,
               flagellum_base_gap, body_subdivisions, flagellum_points_per_band,
               flagellum_bands, flagellum_cap_rings]
    properties:
      body_length:
        description: Length of the prolate ellipsoidal cell body along x1 (its anterior pole at x0).
        type: number
        exclusiveMinimum: 0
        default: 1.1
      body_diameter:
        description: Diameter of the body's circular cross-sections.
        type: number
        exclusiveMinimum: 0
        default: 0.35
      flagellum_length:
        description: Arclength of the flagellar centreline, from x0 to the distal tip.
        type: number
        exclusiveMinimum: 0
        default: 1.3
      flagellum_diameter:
        description: Diameter of the capped tube that represents the flagellum.
        type: number
        exclusiveMinimum: 0
        default: 0.03
      flagellum_base_gap:
        description: >
          Arclength between x0 (the body's anterior pole) and the apex of the flagellum's
          basal cap, so that body and flagellum surfaces never touch.
        type: number
        minimum: 0
        default: 0.01
      body_subdivisions:
        description: Icosphere subdivisions of the body mesh; 20·4^k triangles (2 gives the paper's 320).
        type: integer
        minimum: 0
        maximum: 5
        default: 2
      flagellum_points_per_band:
        description: Vertices per circular band of the flagellum mesh.
        type: integer
        minimum: 3
        default: 6
      flagellum_bands:
        description: >
          Circular bands along the cylindrical part of the flagellum; the mesh has
          2·points_per_band·(bands + 2·cap_rings) triangles (324 for the paper's 6, 25, 1).
        type: integer
        minimum: 2
        default: 25
      flagellum_cap_rings:
        description: Latitude rings on each hemispherical cap, besides its equator and pole.
        type: integer
        minimum: 0
        default: 1
  beat:
    description: >
      The planar single-sine beat x2 = A[sin(2πξ/λ ± 2πft) − sin(±2πft)] (workflow/leishsim/README.md), in
      units of 10 µm and 0.1 s.
    type: object
    additionalProperties: false
    required: [amplitude, wavelength, frequency, mode]
    properties:
      amplitude:
        description: Amplitude A of the wave (positive; with none the cell does not swim).
        type: number
        exclusiveMinimum: 0
        default: 0.18
      wavelength:
        description: Wavelength λ along x1.
        type: number
        exclusiveMinimum: 0
        default: 1.3
      frequency:
        description: Beat frequency f (2.8 is 28 Hz).
        type: number
        exclusiveMinimum: 0
        default: 2.8
      mode:
        description: puller (wave from tip to base, as in Leishmania) or pusher (the wave reversed).
        type: string
        enum: [puller, pusher]
        default: puller
  free_swimming:
    description: Free swimming in the bulk (results/movies/free_swimming.webm, Supplementary Movie 1).
    type: object
    additionalProperties: false
    required: [beats, steps_per_beat, movie_fps]
    properties:
      beats:
        description: Duration in beat periods.
        type: number
        exclusiveMinimum: 0
        default: 4
      steps_per_beat:
        description: Heun steps per beat period (fixed step in the bulk); each step is one movie frame.
        type: integer
        minimum: 2
        default: 40
      movie_fps:
        description: Frames per second of the movie.
        type: integer
        minimum: 1
        default: 20
  drag_difference:
    description: >
      Table 1 of Walker et al. (2019), results/tables/drag_difference.{csv,tex}: the percentage
      by which the axial drag on the wall-facing half of the translating cell (flagellum straight)
      exceeds that on the bulk-facing half (workflow/leishsim/README.md).
    type: object
    additionalProperties: false
    required: [h, theta_over_pi, body_lengths, body_length_theta_over_pi, elements]
    properties:
      elements:
        description: >
          Element geometries the table is computed with: curved (6-node, the exact surface; the
          LaTeX table) and flat (the chord triangles, most likely the study's), each compared
          with the study's values in results/tables/drag_difference_comparison.csv.
        type: array
        items: {enum: [curved, flat]}
        minItems: 1
        uniqueItems: true
        default: [curved, flat]
      h:
        description: Heights h of the flagellar base above the wall, the table's rows.
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 1
        default: [0.6, 0.8, 1.0, 1.2]
      theta_over_pi:
        description: Angles θ/π of the first part of the table (0 and 1 excluded, where no half faces the wall).
        type: array
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        minItems: 1
        default: [0.2, 0.3, 0.4, 0.5]
      body_lengths:
        description: Body lengths of the second part of the table, at the swimmer's aspect ratio.
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 1
        default: [0.11, 0.44, 0.77, 1.1]
      body_length_theta_over_pi:
        description: The angle θ/π of the second part of the table.
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.4
  phase_planes:
    description: >
      Beat-averaged phase planes ḣ = F(h, θ), θ̇ = G(h, θ) (Walker et al. 2019, §2.6, Figs. 6–7),
      each computed on its grid in chunk jobs of thetas_per_job angles, with nullclines, fixed
      points and sample trajectories on the interpolated field: results/figures/phase_plane_<name>.pdf
      and results/tables/phase_planes.csv. A pusher plane with the body and grids of a puller
      plane is that plane time-reversed (F and G negated, exact for the beat averages), derived
      from it with no solve.
    type: object
    additionalProperties: false
    required: [n_phases, contact_gap, thetas_per_job, trajectory_duration, trajectory_step, planes]
    properties:
      thetas_per_job:
        description: >
          Angles θ of a plane's grid computed by one chunk job (the last may have fewer). Several
          to a job pay a job's start-up and the swimmer's phase states once; on a cluster, 1
          spreads every angle to a job of its own.
        type: integer
        minimum: 1
        default: 7
      n_phases:
        description: >
          Equally spaced beat phases averaged per configuration (even); every other phase gives
          the n/2-point average whose difference from the n-point one is the reported averaging error.
        type: integer
        minimum: 2
        multipleOf: 2
        default: 16
      contact_gap:
        description: A configuration whose gap to the wall falls below this at any phase is masked (10 µm units).
        type: number
        minimum: 0
        default: 0.001
      trajectory_duration:
        description: Longest time of a sample trajectory on the interpolated field (units of 0.1 s).
        type: number
        exclusiveMinimum: 0
        default: 200.0
      trajectory_step:
        description: Runge–Kutta step of the sample trajectories (units of 0.1 s).
        type: number
        exclusiveMinimum: 0
        default: 0.05
      planes:
        description: The phase planes by name; each gives results/figures/phase_plane_<name>.pdf.
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9]+(_[A-Za-z0-9]+)*$"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [mode, body_volume_factor, h, theta_over_pi, starts, title]
          properties:
            title: {type: string, description: Title of the figure.}
            mode:
              description: Beat of this plane's swimmer (the beat section's other parameters are kept).
              enum: [puller, pusher]
            body_volume_factor:
              description: Body volume relative to the swimmer section's, at fixed aspect ratio (0.01 is §3.4's reduced body).
              type: number
              exclusiveMinimum: 0
            h:
              description: >
                Grid of heights h, evenly spaced, above 0; a grid whose every point reaches the
                wall (below contact at every θ of the plane) is refused when the config is read.
              allOf:
                - $ref: "#/$defs/grid"
                - properties:
                    start: {exclusiveMinimum: 0}
                    stop: {exclusiveMinimum: 0}
            theta_over_pi:
              description: Grid of angles θ/π within [0, 1] (the mirror symmetry gives the rest), evenly spaced.
              allOf:
                - $ref: "#/$defs/grid"
                - properties:
                    start: {minimum: 0, maximum: 1}
                    stop: {minimum: 0, maximum: 1}
            starts:
              description: Starting points [θ/π, h] of the sample trajectories.
              type: array
              items:
                type: array
                prefixItems:
                  - {type: number, minimum: 0, maximum: 1}
                  - {type: number, exclusiveMinimum: 0}
                minItems: 2
                maxItems: 2
  long_time:
    description: >
      Long-time simulations near the wall (Walker et al. 2019, §3.2, §3.5, Fig. 8, Supplementary
      Movies 2–5): each run is one job, results/trajectories/<run>.parquet; outcomes and contact
      points in results/tables/long_time.csv.
    type: object
    additionalProperties: false
    required: [steps_per_beat, checkpoint_beats, runs, trajectory_figure, alignment_figure, alignment_rates,
               pusher_figure, step_check, movies, movie_fps]
    properties:
      steps_per_beat:
        description: Largest Heun step as a fraction of the beat period (the step shrinks near the wall).
        type: integer
        minimum: 2
        default: 20
      checkpoint_beats:
        description: >
          A long-time run or sweep value saves its trajectory so far under results/checkpoints/
          every this many beat periods; a job killed and started again with the same parameters
          and code resumes from it (the trajectory is the uninterrupted one, row for row).
        type: number
        exclusiveMinimum: 0
        default: 2
      runs:
        description: The runs by name.
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9]+(_[A-Za-z0-9]+)*$"}
        additionalProperties: {$ref: "#/$defs/run"}
      trajectory_figure:
        description: Runs drawn in results/figures/long_time_trajectory.pdf (Fig. 8).
        type: array
        items: {type: string}
        minItems: 1
      alignment_figure:
        description: >
          Runs whose roll ψ̄(t) and angle θ̄(t) are drawn in results/figures/beat_plane_alignment.pdf,
          one panel per start (θ/π, h).
        type: array
        items: {type: string}
        minItems: 1
      pusher_figure:
        description: Runs whose h̄(t) and θ̄(t) are drawn in results/figures/pusher_near_wall.pdf.
        type: array
        items: {type: string}
        minItems: 1
      step_check:
        description: >
          The step-convergence controls (results/tables/long_time_step_check.csv, one row each):
          a run at the production step and the same run with more steps per beat, compared by
          their running one-period means; with a third run at a smaller step still (finest), the
          three give the observed order of the end roll and its extrapolated drift.
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [production, refined]
          properties:
            production: {type: string, description: The run at the production step.}
            refined: {type: string, description: The same run with a larger steps_per_beat.}
            finest: {type: string, description: "Optional: the same run with a larger steps_per_beat still."}
      alignment_rates:
        description: >
          Grid of frozen configurations (θ/π × h) at which the beat-averaged rates ḣ, θ̇ and ψ̇ of
          each listed run's body are computed, at that run's start roll
          (results/trajectories/beat_plane_roll_rates.parquet).
        type: object
        additionalProperties: false
        required: [runs, theta_over_pi, h]
        properties:
          runs:
            description: Runs whose body and start roll are used (bodies differ between them).
            type: array
            items: {type: string}
            minItems: 1
          theta_over_pi:
            type: array
            items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
            minItems: 1
          h:
            type: array
            items: {type: number, exclusiveMinimum: 0}
            minItems: 1
      movies:
        description: Runs rendered as results/movies/<run>.webm.
        type: array
        items: {type: string}
      movie_fps:
        description: Frames per second of the movies (one frame per accepted step).
        type: integer
        minimum: 1
        default: 20
  sweeps:
    description: >
      Morphology and wall-force sweeps (Appendix C, Fig. C.1): every value is its own job,
      results/sweeps/<sweep>/<index>.parquet, drawn in results/figures/sweep_<sweep>.pdf.
    type: object
    propertyNames: {pattern: "^[A-Za-z0-9]+(_[A-Za-z0-9]+)*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [parameter, values, run, plot]
      properties:
        parameter:
          description: The run key that varies.
          enum: [body_length, aspect_ratio, body_volume_factor, wall_force]
        values:
          description: Its values, one job each.
          type: array
          items: {type: number, exclusiveMinimum: 0}
          minItems: 1
        run:
          description: The run every member starts from.
          $ref: "#/$defs/run"
        plot:
          description: "path: smoothed (θ/π, h) paths; angle: θ/π against time."
          enum: [path, angle]
  video:
    description: >
      Synthetic microscopy with ground truth (Walker et al. 2019, §2.1–2.2, §3.1): the cell
      population, its imaging conditions and the tracking products (Fig. 1, Fig. 4).
    type: object
    additionalProperties: false
    required: [seed, population, degraded_population, conditions, bulk_montage_frames]
    properties:
      seed:
        description: Seed of the population draw and of every video's noise.
        type: integer
        minimum: 0
        default: 2019
      population:
        description: Cells imaged in the default condition (the paper analysed 126); at least 2.
        type: integer
        minimum: 2
        default: 126
      degraded_population:
        description: Cells imaged in each degraded condition (lower signal-to-noise, defocus).
        type: integer
        minimum: 1
        default: 40
      conditions:
        description: >
          Imaging conditions, each a set of overrides of leishsim.video.synth.Imaging
          (e.g. photons_per_level, read_noise, defocus); "default" must be present.
        type: object
        required: [default]
        additionalProperties:
          type: object
          propertyNames:
            enum: [exposure, psf_sigma_um, body_contrast, flagellum_contrast, halo_sigma_um, halo_strength,
                   background, illumination_gradient, photons_per_level, read_noise, defocus]
          additionalProperties: {type: number}
        default: {default: {}, low_snr: {photons_per_level: 5.0, read_noise: 3.0}, defocus: {defocus: 0.5}}
      bulk_montage_frames:
        description: Frames of the dark-field bulk video overlaid in the Fig. 1 montage.
        type: integer
        minimum: 1
        default: 6
      cells_per_job:
        description: >
          Videos synthesised, and tracked, by one job. A video takes seconds, about as long
          as a job's start-up, so batches save time on one machine; 1 spreads them widest
          on a cluster.
        type: integer
        minimum: 1
        default: 10
      figure_cells:
        description: >
          The default-condition cells that the video figures show: Fig. 1's two confined
          frames (confined), its dark-field bulk montage (bulk), and Fig. 4's spectrum and
          model beat (sample). Each must be one of the population's cells.
        type: object
        additionalProperties: false
        properties:
          confined:
            type: array
            items: {type: string, pattern: "^cell_[0-9]{3}$"}
            minItems: 2
            maxItems: 2
            default: [cell_000, cell_001]
          bulk: {type: string, pattern: "^cell_[0-9]{3}$", default: cell_002}
          sample: {type: string, pattern: "^cell_[0-9]{3}$", default: cell_000}
        default: {confined: [cell_000, cell_001], bulk: cell_002, sample: cell_000}
      bulk_um_per_px:
        description: Pixel size (µm) of Fig. 1's dark-field montage, a lower magnification than the videos'.
        type: number
        exclusiveMinimum: 0
        default: 0.5
  videos:
    description: Users' own videos, each tracked and analysed like the synthetic ones.
    type: array
    default: []
    items:
      type: object
      additionalProperties: false
      required: [name, path, fps, um_per_px, condition]
      properties:
        name:
          type: string
          pattern: "^[A-Za-z0-9_][A-Za-z0-9_.-]*$"
          description: >
            Identifier used in output names, unique among the videos: letters, digits, _, - and .,
            not starting with a dot or a dash.
        path: {type: string, description: AVI or TIFF stack, relative to the working directory or absolute.}
        fps: {type: number, exclusiveMinimum: 0, description: Frames per second.}
        um_per_px: {type: number, exclusiveMinimum: 0, description: Micrometres per pixel.}
        condition: {type: string, description: Free label carried into the results table.}
  population_runs:
    description: >
      Each tracked cell simulated as itself (results/tables/population_behaviour.csv,
      results/figures/population_behaviour.pdf): the first cells of the default-condition
      population and every video of `videos`, each mapped to its own virtual promastigote
      and making the same approach to the wall, one job per cell.
    type: object
    additionalProperties: false
    required: [cells, approach, mesh]
    properties:
      cells:
        description: >
          How many cells of the default-condition population, from cell_000 on (their shapes are
          the first points of a scrambled Sobol sequence, so the first n follow the population's
          law closely at any n); at most video.population.
        type: integer
        minimum: 0
      approach:
        description: The same approach for every cell (a puller without a surface force, beat plane containing the wall normal).
        type: object
        additionalProperties: false
        required: [theta_over_pi, start_gap, beats, steps_per_beat]
        properties:
          theta_over_pi: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5,
                          description: Start angle θ/π of the cell axis from the direction into the wall.}
          start_gap: {type: number, exclusiveMinimum: 0,
                      description: Height of the cell's lowest surface point at the start (10 µm).}
          beats: {type: number, exclusiveMinimum: 0, description: Longest run, in the cell's own beat periods.}
          steps_per_beat: {type: integer, minimum: 2, description: The largest step is T/steps_per_beat.}
      mesh:
        description: >
          How a measured cell's flagellum is meshed and which cells are simulated
          (leishsim.swimmer.mesh_rule.MeshRule); the fewest bands, the points per band, the cap
          rings and the body's subdivisions are those of `swimmer`.
        type: object
        additionalProperties: false
        properties:
          band_length_per_bend_radius: {type: number, exclusiveMinimum: 0,
                                        description: Band length over the beat's tightest bend radius 1/(A k²), before the speed check.}
          swimming_speed_tolerance:
            description: >
              The bands are refined by 1.25 until the free-space swimming speed changes by at most this
              fraction from one mesh to the next, and the coarser is used; null builds the first mesh unchecked.
            type: [number, "null"]
            exclusiveMinimum: 0
          speed_phases: {type: integer, minimum: 1, description: Beat phases over which the speed check averages.}
          max_element_aspect:
            description: >
              The most a ring's vertex spacing around the flagellum, 2πr/P, may be in band lengths L_f/n:
              the points per ring P are raised in steps of two where the bands would make slivers.
            type: number
            exclusiveMinimum: 0
          min_bend_radius_per_flagellum_radius: {type: number, minimum: 1,
                                                 description: Cells bending tighter than this many flagellum radii are not simulated.}
          max_bands: {type: integer, minimum: 2, description: Cells needing more bands to run on are not simulated (the speed check's finer mesh may have more).}
          base_gaps:
            description: Flagellar base gaps (10 µm) tried in turn until the flagellum clears the body over a beat.
            type: array
            items: {type: number, minimum: 0}
            minItems: 1
          clearance_phases: {type: integer, minimum: 1, description: Phases of the beat at which the clearance is checked.}
  validation:
    description: >
      Validation of the boundary element solver against exact solutions
      (results/tables/solver_validation.csv, results/figures/solver_convergence.png).
    type: object
    additionalProperties: false
    required: [body_subdivisions, convergence_subdivisions, tube_resolutions, slender_spheroid_resolutions, near_contact]
    properties:
      body_subdivisions:
        description: Icosphere subdivisions of the spheres and spheroids of the table (2 gives the study's 320 elements).
        type: integer
        minimum: 1
        maximum: 4
        default: 2
      convergence_subdivisions:
        description: Subdivision levels of the convergence study (at least two; 4 is 5120 elements).
        type: array
        items: {type: integer, minimum: 1, maximum: 4}
        minItems: 2
        uniqueItems: true
        default: [1, 2, 3, 4]
      tube_resolutions:
        description: >
          Meshes of the straight flagellum (1.3 × 0.03) compared with slender-body theory, each
          [points_per_band, bands, cap_rings].
        type: array
        minItems: 1
        items:
          type: array
          items: {type: integer, minimum: 1}
          minItems: 3
          maxItems: 3
        default: [[6, 25, 1], [12, 49, 3], [24, 97, 7]]
      slender_spheroid_resolutions:
        description: >
          Ring meshes of the slender spheroids of aspect ratio 20 and 43 (the flagellum's)
          compared with Chwang & Wu's exact resistances, each [rings, points_per_ring]
          (leishsim.geometry.ringed_spheroid; 2 · rings · points elements).
        type: array
        minItems: 1
        items:
          type: array
          items: {type: integer, minimum: 3}
          minItems: 2
          maxItems: 2
        default: [[16, 6], [48, 8]]
      near_contact:
        description: >
          Near-contact accuracy (results/tables/near_contact_convergence.csv): the beat-averaged
          (ḣ, θ̇, ψ̇) of frozen configurations just above the contact height, on a sequence of
          flagellum meshes and with a refined near-wall quadrature (leishsim.analysis.near_contact).
        type: object
        additionalProperties: false
        required: [configurations, flagellum_meshes, refined_quadrature, n_phases, refine_below_gap, tolerance]
        properties:
          configurations:
            description: Frozen configurations, each its own job; gap is the height above the production swimmer's contact height.
            type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [mode, theta_over_pi, gap]
              properties:
                mode: {enum: [puller, pusher]}
                theta_over_pi: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
                roll_over_pi:
                  description: Roll ψ/π of the beat plane about the cell axis (0, the planar configuration, by default); a rolled configuration adds ψ̇ to the rates checked.
                  type: number
                  minimum: -0.5
                  maximum: 0.5
                gap: {type: number, exclusiveMinimum: 0}
          flagellum_meshes:
            description: >
              Flagellum meshes [points_per_band, bands, cap_rings], the production mesh first, refined
              in points per band; at least three, for the observed order and Richardson's error estimate.
            type: array
            minItems: 3
            items:
              type: array
              items: {type: integer, minimum: 1}
              minItems: 3
              maxItems: 3
          refined_quadrature:
            description: Quadrature settings (changes to leishsim.stokes.assembly.DEFAULT_QUADRATURE) of the extra level on the production mesh.
            type: object
            minProperties: 1
          n_phases:
            description: Phases of the beat average (even); the meshes are compared at equal phases.
            type: integer
            minimum: 2
            default: 8
          refine_below_gap:
            description: >
              The phases whose gap to the wall (production mesh) is below this are solved on every
              flagellum mesh; the others, whose flow the coarse meshes resolve, on the first three
              only, and the two parts' Richardson estimates are added (leishsim.analysis.near_contact).
              The default is about the production flagellum's element length. 10 µm units.
            type: number
            exclusiveMinimum: 0
            default: 0.05
          tolerance:
            description: Largest estimated relative error of the finest mesh, and effect of the quadrature, for a configuration to count as converged.
            type: number
            exclusiveMinimum: 0
            default: 0.01
  figures:
    description: Rendering of figures.
    type: object
    additionalProperties: false
    required: [dpi, configuration]
    properties:
      dpi:
        description: Resolution of raster figures (PNG), dots per inch.
        type: integer
        minimum: 50
        maximum: 1200
        default: 300
      configuration:
        description: >
          The configuration (h, θ) drawn in results/figures/configuration_and_drag.pdf (the
          study's Figs. 3 and 5): its definition, and the axial drag of the two halves of the
          straight cell translating along its axis there.
        type: object
        additionalProperties: false
        required: [h, theta_over_pi]
        properties:
          h: {type: number, exclusiveMinimum: 0, default: 0.6, description: Height of the flagellar base.}
          theta_over_pi:
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
            default: 0.4
            description: Angle θ/π of the cell axis from the direction into the wall.
        default: {h: 0.6, theta_over_pi: 0.4}
$defs:
  grid:
    type: object
    additionalProperties: false
    required: [start, stop, points]
    properties:
      start: {type: number, description: First value.}
      stop: {type: number, description: Last value (≥ start; checked when the config is read).}
      points: {type: integer, minimum: 2, description: Number of evenly spaced values.}
  run:
    description: >
      One long-time run (leishsim.analysis.run_spec.RunSpec, which also checks it and holds
      the defaults of the optional keys).
    type: object
    additionalProperties: false
    required: [mode, theta_over_pi, h, beats, wall_force]
    properties:
      mode: {enum: [puller, pusher], description: Direction of the beat's wave.}
      theta_over_pi: {type: number, minimum: 0, maximum: 1,
                      description: Initial angle θ/π of the cell axis from the direction into the wall.}
      h:
        type: number
        exclusiveMinimum: 0
        description: >
          Initial height of the flagellar base. The cell's surface must clear the wall at the
          start and, for a run without the wall force, held there over its first beat, which
          would otherwise end at contact at once (checked when the config is read).
      roll_over_pi:
        type: number
        minimum: -1
        maximum: 1
        description: Initial roll ψ/π of the beat plane about the cell axis (0, the default, contains the wall normal).
      start_phase:
        type: number
        minimum: 0
        exclusiveMaximum: 1
        description: Fraction of the beat cycle at the start (default 0; 0.5 starts half a beat on).
      beats: {type: number, exclusiveMinimum: 0, description: Duration in beat periods.}
      wall_force: {type: number, minimum: 0, description: Strength g of the repulsive wall force (0 for none; the run then stops at contact).}
      steps_per_beat: {type: integer, minimum: 2, description: This run's largest step as a fraction of the period (default long_time.steps_per_beat).}
      body_length: {type: number, exclusiveMinimum: 0, description: Body length at the swimmer's aspect ratio (default the swimmer's).}
      aspect_ratio: {type: number, exclusiveMinimum: 0, description: Body length / diameter at its length.}
      body_volume_factor: {type: number, exclusiveMinimum: 0, description: Body volume relative to the swimmer's, aspect ratio kept.}
