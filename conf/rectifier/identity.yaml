# The frame is already the screenshot (the simulated phone's own pixels).
name: identity
