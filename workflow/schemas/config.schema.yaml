# JSON schema (draft-07, written in YAML) of a workflow config: workflow/config/{smoke,quick,paper}.yaml.
# The Snakefile validates the merged config against it before building the DAG; unknown keys are
# errors, as in vibro's own configs. All quantities in SI units unless the key says otherwise;
# the two-block model is dimensionless (m = k = l0 = 1).
$schema: "http://json-schema.org/draft-07/schema#"
description: vibro workflow configuration
type: object
additionalProperties: false
required: [scale, twoblock, crosscheck, dem, speed]

definitions:
  # A path the rules put into shell commands (quoted, rules/common.smk): held to letters, digits
  # and / . _ - (not first), so no value can carry a shell command, and so that every tool the
  # workflow runs (vibro, pdflatex, the scripts' space-separated lists) reads it as written.
  path:
    type: string
    pattern: "^[A-Za-z0-9_./][A-Za-z0-9_./-]*$"
  # A name that becomes part of a path (the scale, a preparation) or a command word.
  name:
    type: string
    pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"
  # Dotted vibro config keys (dem.overrides, dem.pack_overrides).
  dotted_keys:
    type: object
    propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*([.][A-Za-z_][A-Za-z0-9_]*)*$"}
  positive_number:
    type: number
    exclusiveMinimum: 0
  positive_list:
    type: array
    minItems: 1
    items: {$ref: "#/definitions/positive_number"}
  # vibro twoblock grid forms: a number, a list, or {min, max, n, log}
  grid:
    oneOf:
      - $ref: "#/definitions/positive_number"
      - $ref: "#/definitions/positive_list"
      - type: object
        additionalProperties: false
        required: [min, max, n]
        properties:
          min: {$ref: "#/definitions/positive_number"}
          max: {$ref: "#/definitions/positive_number"}
          n: {type: integer, minimum: 1}
          log: {type: boolean}
  twoblock_override:
    description: >-
      keys replaced in the base config (docs/twoblock.md); mappings merge key by key except
      `sweep`, which is replaced whole
    type: object
    additionalProperties: false
    properties:
      model:
        type: object
        additionalProperties: false
        properties:
          kind: {enum: [two_block, one_particle]}
          beta: {enum: [1, 1.5]}
          spring: {enum: [compression, length], description: "force law, docs/twoblock.md"}
          k1: {$ref: "#/definitions/positive_number"}
          k2: {$ref: "#/definitions/positive_number"}
          gamma: {$ref: "#/definitions/positive_number"}
          l0: {$ref: "#/definitions/positive_number"}
          mass: {$ref: "#/definitions/positive_number"}
          gamma0: {$ref: "#/definitions/grid"}
          alpha: {type: number}
      drive:
        type: object
        additionalProperties: false
        properties:
          A: {$ref: "#/definitions/grid"}
          F_P: {$ref: "#/definitions/grid"}
      sweep:
        type: object
        additionalProperties: false
        minProperties: 1
        maxProperties: 1
        properties:
          f: {$ref: "#/definitions/grid"}
          Gamma: {$ref: "#/definitions/grid"}
      transient_periods: {type: integer, minimum: 1}
      measure_periods: {type: integer, minimum: 2}
      irregular_periods: {type: integer, minimum: 2}
      max_orbit_period: {type: integer, minimum: 1}
      max_transient_time: {$ref: "#/definitions/positive_number"}
      tolerance: {type: number, minimum: 1.0e-14, maximum: 1.0e-4}
  twoblock_job:
    type: object
    additionalProperties: false
    required: [base, mu_min]
    properties:
      base: {$ref: "#/definitions/path", description: "vibro twoblock config the job starts from"}
      mu_min: {type: boolean, description: "run with --mu-min"}
      override: {$ref: "#/definitions/twoblock_override", default: {}}
  dem_study:
    description: one DEM study - the runs of the product amplitudes x frequencies x pressures x seeds
    type: object
    additionalProperties: false
    required: [variant, amplitudes_m, frequencies_Hz, pressures_Pa]
    properties:
      variant:
        enum: [vane, novane, wallpower, plate]
        description: >-
          vane: vane and glued-sphere lid; novane: lid only (K studies); wallpower: no vane, no
          lid, walls without tangential force (w_d); plate: vane and the analytic plate lid
      amplitudes_m: {$ref: "#/definitions/positive_list"}
      frequencies_Hz: {$ref: "#/definitions/positive_list"}
      pressures_Pa: {$ref: "#/definitions/positive_list"}
      seeds: {type: integer, minimum: 1, default: 1, description: "independent packings 1..seeds"}

properties:
  scale:
    $ref: "#/definitions/name"
    description: >-
      names the results folder results/<scale>/ and is recorded in every sidecar: smoke, quick
      and paper are the shipped scales; a study of one's own takes a name of its own (letters,
      digits, _ and -; workflow/config/examples/mystudy.yaml)
  vibro: {$ref: "#/definitions/path", default: build/vibro, description: "the vibro binary"}
  lmp: {$ref: "#/definitions/path", default: lmp, description: "LAMMPS binary (rules/lammps.smk)"}
  results: {$ref: "#/definitions/path", default: results, description: "root of the results/<scale>/ trees"}
  slurm:
    type: object
    additionalProperties: false
    description: "SLURM site details (rules/slurm.smk); the environment's VIBRO_SLURM_ACCOUNT / VIBRO_SLURM_PARTITION take precedence"
    properties:
      account: {$ref: "#/definitions/name"}
      partition: {$ref: "#/definitions/name"}
  verify_runs: {enum: [true, false, "true", "false"], default: false, description: "target verify: make every table first (DEM runs included) instead of evaluating the existing ones (--config verify_runs=true)"}

  twoblock:
    type: object
    additionalProperties: false
    required: [fig7, fig8_hertz, fig8_hooke, one_particle_energy]
    properties:
      fig7: {$ref: "#/definitions/twoblock_job"}
      fig8_hertz: {$ref: "#/definitions/twoblock_job"}
      fig8_hooke: {$ref: "#/definitions/twoblock_job"}
      one_particle_energy: {$ref: "#/definitions/twoblock_job"}

  crosscheck:
    type: object
    additionalProperties: false
    required: [tests]
    properties:
      tests:
        description: GoogleTest binaries of tests/verification, run with --gtest_output=json
        type: object
        additionalProperties: false
        required: [two_body, shaken_bed]
        properties:
          two_body: {$ref: "#/definitions/path"}
          shaken_bed: {$ref: "#/definitions/path"}

  experiment:
    description: >-
      experimental data files (not available offline); a missing file leaves the panel with a note
    type: object
    additionalProperties: false
    properties:
      fig3a: {$ref: "#/definitions/path", default: reference/experiment/fig3a_eta_vs_gamma.csv}
    default: {}

  report:
    description: the report results/<scale>/report/report.pdf (rules/paper.smk)
    type: object
    additionalProperties: false
    properties:
      speed_table:
        type: boolean
        default: false
        description: >-
          include the speed-against-error table, results/<scale>/speed/speed_vs_error.csv
          (columns knob, value, cost_s, quantity, error); true makes that file an input
      convergence:
        oneOf:
          - {$ref: "#/definitions/path"}
          - {type: array, items: {$ref: "#/definitions/path"}}
          - {type: "null"}
        default: reference/convergence/seed_windows
        description: >-
          folder, or list of folders (a study run in parts), of a convergence study at the
          seed's windows (table.csv, answers.csv, running_means.csv of the target
          `convergence`): the report shows it and Figures 1 and 3 mark its points; null, or a
          folder without those files, leaves it out
      seed_windows:
        oneOf:
          - {$ref: "#/definitions/path"}
          - {type: "null"}
        default: reference/seed_windows
        description: >-
          folder of the seed-window study's committed tables (runs.csv, points.csv,
          seeds_vs_stderr.csv, fits.csv, claims.csv of the target `seed_windows`, and
          reasons.yaml): the report's section "At the seed's windows" states their verdicts;
          a folder without those tables gives a sentence saying so; null leaves the section out
    default: {}

  dem:
    description: >-
      DEM sweeps of Figures 1-6 in the vane rheometer (rules/dem.smk). Each study is a grid of
      runs from packings made per (vane or not, p, seed); t0 and T set the measuring window.
    type: object
    additionalProperties: false
    required: [enabled, base, time, threads, studies, snapshot]
    properties:
      enabled: {type: boolean, description: "false: the DEM figures and claims are skipped"}
      base: {$ref: "#/definitions/path", description: "base vibro config of every DEM job"}
      threads:
        description: >-
          threads per DEM job: a count, or auto (chosen from timings on this machine, rule
          dem_thread_choice; packings then use one thread)
        oneOf:
          - {type: integer, minimum: 1}
          - {const: auto}
      max_threads:
        type: integer
        minimum: 1
        description: "dem.threads auto: the most threads timed (default: the cores the workflow may use)"
      thread_probe:
        type: object
        additionalProperties: false
        description: "dem.threads auto: the timing runs of the snapshot point"
        properties:
          steps: {type: integer, minimum: 2, default: 2000, description: "steps per timing run"}
          rounds: {type: integer, minimum: 1, default: 3, description: "timings per count (minimum kept)"}
      checkpoint_every:
        type: integer
        minimum: 0
        default: 0
        description: "steps between checkpoints of a run (0: none); a rerun resumes from the last"
      time:
        type: object
        additionalProperties: false
        required: [dt, transient, measure]
        properties:
          dt: {$ref: "#/definitions/positive_number", description: "time step [s]"}
          transient: {$ref: "#/definitions/positive_number", description: "t0 [s]"}
          measure: {$ref: "#/definitions/positive_number", description: "T [s]"}
      overrides:
        $ref: "#/definitions/dotted_keys"
        description: "dotted vibro config keys set in every run config (e.g. output.observe_every)"
      lid:
        enum: [spheres, plate]
        default: spheres
        description: >-
          the lid of the lidded variants (vane, novane) and the lid their packings settle
          under; plate with time.dt = 2.5e-5 is the fast mode (docs/rheometer.md, "Fast mode")
      pack_overrides:
        $ref: "#/definitions/dotted_keys"
        description: >-
          dotted vibro config keys set in every packing config: the scale's preparation of the
          bed (e.g. scene.prepare.pour_shake, the compacting shaken pour;
          reference/convergence/README.md)
      snapshot:
        description: the run rendered in Figure 2 (one of the grid points above)
        type: object
        additionalProperties: false
        required: [variant, amplitude_m, frequency_Hz, pressure_Pa]
        properties:
          variant: {enum: [vane, novane, wallpower, plate]}
          amplitude_m: {$ref: "#/definitions/positive_number"}
          frequency_Hz: {$ref: "#/definitions/positive_number"}
          pressure_Pa: {$ref: "#/definitions/positive_number"}
      studies:
        type: object
        additionalProperties: false
        required: [fig1_K_map, fig3_eta_gamma, fig3_K_gamma, fig4_eta_pressure, fig5_K_pressure,
                   fig6_wall_power]
        properties:
          fig1_K_map: {$ref: "#/definitions/dem_study"}
          fig3_eta_gamma: {$ref: "#/definitions/dem_study"}
          fig3_K_gamma: {$ref: "#/definitions/dem_study"}
          fig4_eta_pressure: {$ref: "#/definitions/dem_study"}
          fig5_K_pressure: {$ref: "#/definitions/dem_study"}
          fig6_wall_power: {$ref: "#/definitions/dem_study"}

  convergence:
    description: >-
      Convergence of K, <Omega> and the lid height with the window, from two preparations
      (rules/convergence.smk, target `convergence`; reference/convergence/README.md).
    type: object
    additionalProperties: false
    required: [base, threads, pressure_Pa, points, time, compare_window, window_s, preparations,
               targets]
    properties:
      base: {$ref: "#/definitions/path", description: "base vibro config of every job"}
      threads: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0, default: 1}
      checkpoint_every: {type: integer, minimum: 0, default: 0}
      observe_every: {type: integer, minimum: 1, description: "steps between series samples"}
      pressure_Pa: {$ref: "#/definitions/positive_number"}
      points:
        description: "drive points [A in m, f in Hz]"
        type: array
        minItems: 1
        items: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/positive_number"}}
      variants:
        type: array
        items: {enum: [vane, novane]}
        default: [vane, novane]
      time:
        type: object
        additionalProperties: false
        required: [dt, transient, measure]
        properties:
          dt: {$ref: "#/definitions/positive_number"}
          transient: {$ref: "#/definitions/positive_number", description: "t0 [s]"}
          measure: {$ref: "#/definitions/positive_number", description: "T [s]"}
      compare_window:
        description: "the window whose bias is measured (the quick scale's t0 and T)"
        type: object
        additionalProperties: false
        required: [transient, measure]
        properties:
          transient: {$ref: "#/definitions/positive_number"}
          measure: {$ref: "#/definitions/positive_number"}
      window_s: {$ref: "#/definitions/positive_number", description: "sliding window width [s]"}
      grid_points: {type: integer, minimum: 2, default: 60}
      preparations:
        description: "name -> scene.prepare keys (two names: the first two are compared)"
        type: object
        minProperties: 2
        propertyNames: {pattern: "^[A-Za-z0-9]+$"}
      scene: {type: object, description: "overrides of the base config's scene (e.g. a reduced apparatus)"}
      targets:
        type: object
        additionalProperties: false
        properties:
          K: {$ref: "#/definitions/positive_number"}
          omega: {$ref: "#/definitions/positive_number"}
          lid_z: {$ref: "#/definitions/positive_number"}

  seed_windows:
    description: >-
      The seed-window study (rules/seed_windows.smk, target `seed_windows`;
      reference/seed_windows/README.md): paper-scale DEM runs of the scale's dem section at the
      parts' points, with and without the vane, and the tables made from them.
    type: object
    additionalProperties: false
    required: [parts]
    properties:
      variants:
        type: array
        minItems: 1
        items: {enum: [vane, novane]}
        default: [vane, novane]
      seeds: {type: integer, minimum: 1, default: 3}
      complete_only:
        enum: [true, false, "true", "false"]
        default: false
        description: >-
          the tables from the runs complete now (RUN.h5 and its .sha256, no .ckpt, .lock or
          .spool beside it) instead of every run (--config 'seed_windows={complete_only: true}')
      runs_root:
        $ref: "#/definitions/path"
        description: >-
          the results/<scale> folder whose dem/runs/ the runs are read from (default: this
          scale's); another folder only with complete_only: its runs are never made here
      parts:
        description: "name -> points [A m, f Hz, p Pa] and/or a grid (amplitudes x frequencies x pressures)"
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9]+$"}
        additionalProperties:
          type: object
          additionalProperties: false
          properties:
            points:
              type: array
              items: {type: array, minItems: 3, maxItems: 3, items: {$ref: "#/definitions/positive_number"}}
            amplitudes_m: {$ref: "#/definitions/positive_list"}
            frequencies_Hz: {$ref: "#/definitions/positive_list"}
            pressures_Pa: {$ref: "#/definitions/positive_list"}
          dependencies:
            amplitudes_m: [frequencies_Hz, pressures_Pa]
            frequencies_Hz: [amplitudes_m, pressures_Pa]
            pressures_Pa: [amplitudes_m, frequencies_Hz]

  speed:
    description: speed against error (rules/speed.smk; docs/model.md, Speed against error)
    type: object
    additionalProperties: false
    required: [point, time, dt_s, skin_m, lid, impact_speeds_m_s]
    properties:
      point:
        type: object
        additionalProperties: false
        required: [amplitude_m, frequency_Hz, pressure_Pa]
        properties:
          amplitude_m: {$ref: "#/definitions/positive_number"}
          frequency_Hz: {$ref: "#/definitions/positive_number"}
          pressure_Pa: {$ref: "#/definitions/positive_number"}
      time:
        type: object
        additionalProperties: false
        required: [transient, measure]
        properties:
          transient: {$ref: "#/definitions/positive_number"}
          measure: {$ref: "#/definitions/positive_number"}
      dt_s: {$ref: "#/definitions/positive_list", description: "finest first: the reference"}
      skin_m: {$ref: "#/definitions/positive_list"}
      lid:
        type: array
        minItems: 1
        items: {enum: [spheres, plate]}
        description: "lid models; the first is the reference"
      fast:
        type: object
        additionalProperties: false
        required: [dt_s, lid]
        description: "the fast mode's shortcuts, run together and compared with the default mode"
        properties:
          dt_s: {$ref: "#/definitions/positive_number"}
          lid: {enum: [spheres, plate]}
      impact_speeds_m_s: {$ref: "#/definitions/positive_list"}
