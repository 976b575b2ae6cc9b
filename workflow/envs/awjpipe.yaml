# The software every rule uses (the repository's own package and its dependencies).
channels:
  - conda-forge
dependencies:
  - python>=3.11
  - pip
  - pip:
      - -e ../..
