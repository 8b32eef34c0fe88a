"""What a camera-and-arm rig shares between its simulated (MuJoCo) and real (DOFBOT, webcam) forms:
the phone case the camera finds, the arm's kinematics and trajectories, and calibration data.
Pure numpy and OpenCV: a real arm driver imports this without MuJoCo."""
