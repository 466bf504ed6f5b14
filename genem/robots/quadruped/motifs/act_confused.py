def act_confused():
    """Act confused: puzzled head tilt with a questioning sound, when something is unclear."""
    play_sound(sound="confused")
    set_body_pose(roll=0.2, pitch=-0.05, speed_scale=0.6)
    wait(seconds=0.6)
    set_body_pose(roll=-0.2, pitch=-0.05, speed_scale=0.6)
    wait(seconds=0.4)
    set_body_pose(speed_scale=0.6)
