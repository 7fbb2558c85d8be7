site_name: rsrkit
site_description: Closed-loop mechanisms on Pinocchio, with the paper's 3-RSR stacks as flagship
repo_url: https://example.invalid/rsrkit
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
nav:
  - Home: index.md
  - Guide:
      - Using rsrkit: usage.md
      - The command line: cli.md
      - Architecture: architecture.md
      - The 3-RSR mechanisms: mechanisms.md
      - Closing the loops (FK, IK): solvers.md
      - Native forward kinematics: native.md
      - Native 3-RSR kernels: kernels.md
      - Degrees of freedom: dof.md
      - Motion and dynamics: motion.md
      - Design synthesis: design.md
      - Calibration: calibration.md
      - Viewing: viewing.md
      - A second opinion (MuJoCo): second_opinion.md
      - MuJoCo agreement: mujoco_agreement.md
      - Measured: measured.md
      - The extended-URDF sidecar: extended_urdf.md
      - Robot corpus: robot_corpus.md
      - Comparison with other tools: comparison.md
      - Paper errata: errata.md
      - Library notes: pinocchio_notes.md
  # The API pages are generated from __all__ by docs/hooks/api.py (one per package).
  - API reference:
      - rsrkit: api/index.md
      - Core:
          - Mechanism and loops: api/core.md
          - Closing the loops: api/core.solve.md
          - Analysis: api/core.analysis.md
          - Dynamics: api/core.dynamics.md
          - Files and robots: api/core.io.md
          - SDF conversion: api/core.io.sdf.md
          - Calibration: api/core.calibration.md
      - 3-RSR family:
          - Stacks, kinematics, workspace: api/rsr.md
          - Design synthesis: api/rsr.design.md
      - Viewing and interop:
          - Viewing and plots: api/viz.md
          - The explorer: api/viz.explorer.md
          - Other engines: api/interop.md
      - Reports, limits, demo: api/reports.md
hooks:
  - docs/hooks/api.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: google
            # Parameters documented together ("rx, ry: ...") and untyped Args entries
            # are kept as written; broken references still fail the strict build.
            docstring_options:
              warn_unknown_params: false
              warn_missing_types: false
            show_source: false
            scoped_crossrefs: true
            show_root_heading: true
            members_order: source
            filters: ["!^_"]
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
