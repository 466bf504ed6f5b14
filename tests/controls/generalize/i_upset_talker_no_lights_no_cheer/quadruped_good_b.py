def i_upset_talker_no_lights_no_cheer():
    """A slow body nod after each line, quietly, and nothing else."""
    for i in range(3):
        listen(timeout=8.0)
        set_body_pose(pitch=0.2, speed_scale=0.3)
        set_body_pose(pitch=0.0, speed_scale=0.3)
    wait(seconds=1.0)
