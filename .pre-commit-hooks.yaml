# pre-commit hook definitions for repositories that keep uavdsl missions.
# Use from a .pre-commit-config.yaml:
#   - repo: <this repository>
#     rev: <tag>
#     hooks:
#       - id: uavdsl-lint
- id: uavdsl-lint
  name: uavdsl lint
  description: Check .mission files for errors and likely mistakes (uavdsl lint).
  entry: uavdsl lint
  language: python
  files: \.mission$
- id: uavdsl-fmt
  name: uavdsl fmt
  description: Check that .mission files are in the canonical layout (uavdsl fmt --check).
  entry: uavdsl fmt --check
  language: python
  files: \.mission$
