# The walker the report runs on, and the one a scenario alone runs on: `build/taga run
# params/thesis/X.yaml` (or params/scenarios/X.yaml) layers X on this file's model (c/README.md,
# "Parameter files"), and the pipeline's config `model:` is read from here. Only `extends:` may
# stand here; name another model first to run a scenario on it: build/taga run MODEL params/thesis/X.yaml
extends: models/taga1995-thesis-uncalibrated.yaml
