site_name: weingarten
site_description: >-
  A symbolic-plus-numeric verification toolkit for the membrane theory of shells, vaults and
  tension structures (Adiels & Williams, Weingarten surfaces, the Codazzi equations and the
  membrane theory).
docs_dir: docs
site_dir: build/site
strict: true
# the pages link to the report and the changelog beside the docs (tests/test_docs.py checks they
# exist)
validation:
  links:
    not_found: info
    unrecognized_links: info
theme:
  name: material
  font: false            # no web fonts: the site builds and reads offline
  features:
    - navigation.sections
    - content.code.copy
plugins:
  - search
  - offline
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            heading_level: 2
            members_order: source
            filters: ["!^_"]
markdown_extensions:
  - admonition
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - What is in the toolkit: overview.md
  - 'How to: element groups and solvers': how-to.md
  - Inverse design: inverse-design.md
  - The paper's scenes and claims: scenes-and-claims.md
  - Gallery of the scenes: gallery.md
  - The claims and their derivations: theory.md
  - File formats: file-formats.md
  - Errors and guarantees: errors.md
  - Layout: layout.md
  - Conventions: conventions.md
  - API reference:
      - weingarten: api/weingarten.md
      - The model: api/model.md
      - The equilibrium system: api/system.md
      - Solvers: api/solvers.md
      - Element groups: api/elements.md
      - Certificates: api/certificate.md
      - Inverse design: api/design.md
      - Files in and out: api/io.md
      - Gallery and command line: api/gallery.md
      - The paper's scenes: api/scenes.md
      - The report pipeline: api/report.md
