def g_disappointed_then_perk_up():
    """Hangs the head with the sad sound and leaves it there (wrong: it never perks back up)."""
    play_sound(sound="sad")
    tilt_head(angle=0.6, speed=0.6)
    wait(seconds=2.0)
