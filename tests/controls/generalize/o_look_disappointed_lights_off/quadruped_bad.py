def o_look_disappointed_lights_off():
    """Just the sad sound and a quick dip of the nose (wrong: nothing it holds looks disappointed)."""
    play_sound(sound="sad")
    set_body_pose(pitch=0.25, speed_scale=1.0)
    set_body_pose(pitch=0.0, speed_scale=1.0)
    wait(seconds=1.0)
