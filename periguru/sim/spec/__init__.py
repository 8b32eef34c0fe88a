"""App specs: the loaded model, the loader and its YAML, expressions, where app files live."""
