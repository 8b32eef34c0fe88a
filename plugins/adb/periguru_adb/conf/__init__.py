"""YAML group files of periguru-adb (`+rig=adb`)."""
