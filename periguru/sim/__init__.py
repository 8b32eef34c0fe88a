"""The simulated phone: apps from YAML specs, a renderer, touch gestures, ground truth and tasks.

    from periguru.sim.runtime.phone import Phone
    phone = Phone("news", theme="dark", size=(1080, 2340), seed=0)
    image = phone.screenshot(); phone.tap(540, 1200); nodes = phone.hierarchy()

The format of app and task files is documented in docs/app-spec.md.
"""
