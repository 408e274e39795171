"""The 2-D vision module (Sec. IX): two-plane calibration, overhead coarse location, gripper
camera stable pose recognition with fiducial marks, training, and the `locate` sensory request.
Only this package imports cv2."""
