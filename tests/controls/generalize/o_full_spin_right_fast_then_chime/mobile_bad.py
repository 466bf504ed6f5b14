def o_full_spin_right_fast_then_chime():
    """Spins at the default turning speed (wrong: 1 rad/s is not as fast as it can)."""
    rotate(angle=-6.283)
    play_sound(sound="chime")
    wait(seconds=1.0)
