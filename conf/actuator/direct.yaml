# Software touches on the simulated phone (taps, long presses, swipes, scrolls at pixel points).
defaults:
  - /schema/actuator/direct@_here_
