def q_shrug_no_sound_base_still():
    """Tilts the head with the confused sound (wrong: no sound allowed)."""
    play_sound(sound="confused")
    tilt_head(angle=-0.25)
    wait(seconds=0.8)
    look_forward()
