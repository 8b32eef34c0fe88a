"""YAML group files of periguru-dofbot (`+rig=dofbot`)."""
