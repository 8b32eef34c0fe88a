# @package _global_
# The simulated rig: the MuJoCo camera looks at the phone, the markers rectifier turns its frame into the
# screenshot, the arm taps with a stylus. Every parameter below is optional (defaults: periguru_mujoco.settings).
# The actuator needs a calibration: make one with `periguru calibrate +rig=mujoco`.
camera: {name: mujoco}
rectifier: {name: markers}
actuator: {name: mujoco}
rig:
  name: mujoco
  calibrator: periguru_mujoco.calibrate:calibrate_from_config
  camera:
    position: [-0.08, 0.0, 0.29]      # m, world (table top z=0, screen centre at the origin, screen top +y)
    look_at: [0.0, 0.0, 0.012]
    roll_deg: 0.0
    fovy_deg: 25.0
    width: 1920
    height: 1080
    exposure_ev: 0.0
    noise: 2.0                        # grey levels (std)
    blur: 0.6                         # px (Gaussian sigma)
    samples: 4                        # multisampling (0: faster, but edges alias into dashes)
  light:
    lamp_position: [-0.25, 0.25, 0.55]
    lamp_strength: 0.5
    ambient: 0.25
    glare_at: [0.58, 0.42]            # fractions of the image
    glare_radius: 0.08
    glare_strength: 0.25
    shadows: false
  arm:
    nominal_base: [0.12, 0.0, 180.0]  # x, y (m), yaw (deg): where the arm is believed to stand
    base_offset: [0.004, -0.003, 1.5] # dx, dy (m), dyaw (deg): the real base's error, found by calibration
    repeatability_deg: 1.0
    backlash_deg: 0.5
    touch_force: 0.3                  # N: a lighter press does not register
    press_depth: 0.006                # m past the glass
    press_along_axis: true            # down the leaning stylus's own axis (false: straight down, the tip slides)
  calibration:
    dir: ""                           # default $PERIGURU_CALIBRATION_DIR, else ~/.cache/periguru/calibration
    path: ""
    grid: 5                           # taps per side (grid x grid points)
