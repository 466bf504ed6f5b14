def q_shrug_no_sound_base_still():
    """Wiggles its whole base left and right as a shrug (wrong: the base must not move)."""
    rotate(angle=0.3)
    rotate(angle=-0.3)
