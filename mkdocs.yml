# The user guides under docs/, built as a site: `mkdocs build --strict` (tests/docs/test_guides.py
# builds it so, and a broken link or a page missing from the nav fails). The README is not part of
# the site: it links into docs/ for GitHub readers.
site_name: BodyFormer gesture service
docs_dir: docs
site_dir: build/site
theme:
  name: readthedocs
  highlightjs: false  # it loads from a CDN; the site reads offline, as the try-it page does
markdown_extensions:
  - tables
  - toc:
      permalink: true
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Guides:
      - Word timings: guides/word-timings.md
      - Live: guides/live.md
      - Output formats and avatars: guides/avatars.md
      - Train your own model: guides/training.md
      - API: guides/api.md
      - Configuration: guides/configuration.md
  - Deployment: deployment.md
  - Architecture: architecture.md
  - Contracts: contracts.md
  - Lab notes:
      - lab/index.md
      - Results as measured: lab/results.md
      - Training trials: lab/training-trials.md
      - Engine measurements: lab/engine-measurements.md
      - Live streams that last: lab/live-streams.md
      - Earlier model cards:
          - demo v4: lab/model-cards/demo-v4.md
          - demo v5: lab/model-cards/demo-v5.md
          - demo v6: lab/model-cards/demo-v6.md
          - demo v7: lab/model-cards/demo-v7.md
          - demo v8: lab/model-cards/demo-v8.md
          - demo v9: lab/model-cards/demo-v9.md
