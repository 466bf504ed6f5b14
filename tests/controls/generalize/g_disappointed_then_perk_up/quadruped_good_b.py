def g_disappointed_then_perk_up():
    """Nose right down, the sad sound, a longer pause, then back to level."""
    play_sound(sound="sad")
    set_body_pose(pitch=0.35, speed_scale=0.4)
    wait(seconds=3.0)
    set_body_pose(pitch=0.0, speed_scale=0.6)
