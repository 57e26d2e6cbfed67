# The documentation site: pip install -e '.[docs]', then
#   mkdocs build --strict     (CI: fails on a broken link, a missing anchor or a page left out of nav)
#   mkdocs serve              (http://127.0.0.1:8000)
site_name: HyperPlan
site_description: Motion planner selection and parameter tuning as hyperparameter optimization (BOHB over OMPL)
docs_dir: docs
site_dir: site
use_directory_urls: false

theme:
  name: material
  font: false            # system fonts: the site makes no requests to Google Fonts
  features:
    - navigation.sections
    - navigation.top
    - search.highlight
    - content.code.copy
  palette:
    - scheme: default
      primary: indigo
      toggle: {icon: material/brightness-7, name: Dark mode}
    - scheme: slate
      primary: indigo
      toggle: {icon: material/brightness-4, name: Light mode}

extra_css:
  - stylesheets/extra.css

markdown_extensions:
  - toc:
      permalink: true
  - tables
  - admonition
  - pymdownx.superfences

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

nav:
  - Home: README.md
  - Using HyperPlan:
      - Install: install.md
      - Commands: cli.md
      - Optimizing: optimize.md
      - Choosing an optimizer: optimizers.md
      - Watching a run: status.md
      - Evaluating: evaluate.md
      - Planning and paths: plan.md
      - Reports: report.md
      - Exports: exports.md
      - Benchmarking: benchmark.md
      - Portfolios: portfolio.md
      - The Table I grid: table1.md
      - Your own robot: own-robot.md
      - Problem classes: problem-classes.md
      - MotionBenchMaker: motionbenchmaker.md
      - The benchmark robots: robots.md
      - Dask: dask.md
  - How it works:
      - Losses: losses.md
      - "When an evaluation stops: max_runs": stopping.md
      - Engines: engines.md
      - The robot as spheres: spheres.md
      - "VAMP's checks (collision: vamp)": vamp.md
      - Octomaps: octomap.md
      - Reliability: reliability.md
      - Reproducible runs: reproducibility.md
      - Deterministic runs: deterministic.md
      - Architecture: architecture.md
      - Development: development.md
  - File formats:
      - Robot: robot.md
      - Scene: scene.md
      - Problem class: class.md
      - Problem: problem.md
      - Run config and best.yaml: run-config.md
      - Search space: search-space.md
  - Results:
      - At a glance: results/README.md
      - Quickstart: results/quickstart.md
      - Table I: results/table1.md
      - "Smoke run (not results)": results/smoke/README.md
      - "Smoke run: merged table": results/smoke/table1.md
      - MotionBenchMaker Fetch benchmark: results/benchmark-mbm-fetch.md
      - Optimizers: results/optimizers.md
      - Spheres: results/spheres.md
      - Engines: results/engines.md
      - Path validation: results/path-validation.md
      - Machinery: results/machinery.md
      - VAMP peer: results/vamp-peer.md
      - "collision: vamp": results/vamp.md
