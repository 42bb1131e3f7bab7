"""Control: ERS-7 leg kinematics, walk engine and gaits, keyframe kicks and blocks, head
control, and the MuJoCo model that measures them (seed report §6)."""
