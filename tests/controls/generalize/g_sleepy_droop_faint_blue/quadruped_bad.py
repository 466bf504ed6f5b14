def g_sleepy_droop_faint_blue():
    """A faint blue and a sinking body, with a yawn-like sad sound (wrong: it was not to make a sound)."""
    set_leds(color="blue", brightness=0.2)
    play_sound(sound="sad")
    set_body_pose(height=-0.12, pitch=0.25, speed_scale=0.2)
    wait(seconds=2.0)
