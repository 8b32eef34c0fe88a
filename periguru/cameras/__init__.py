"""Built-in cameras for real hardware (the simulated phone's own camera is periguru.sim.plugins.screenshot)."""
