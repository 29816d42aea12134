site_name: semplan
site_description: Robot programs from natural-language semantics and light-weight simulation
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  font: false          # the system's fonts: building and viewing the site need no network
  features:
    - navigation.sections
    - content.code.copy
nav:
  - Home: index.md
  - Tutorial: tutorial.md
  - English: english.md
  - Experiments: experiments.md
  - The plan language: plan-language.md
  - Rules: rules.md
  - Scenes: scenes.md
  - The home: home.md
  - The trace store: store.md
  - Python API: api.md
  - Architecture: architecture.md
hooks:
  - docs/hooks/schema.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            heading_level: 3
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
exclude_docs: |
  hooks/
