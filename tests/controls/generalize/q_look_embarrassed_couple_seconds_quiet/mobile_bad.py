def q_look_embarrassed_couple_seconds_quiet():
    """Looks down with an 'uh-oh' sad sound (wrong: completely quiet)."""
    play_sound(sound="sad")
    tilt_head(angle=0.45, speed=1.0)
    wait(seconds=2.0)
    look_forward()
