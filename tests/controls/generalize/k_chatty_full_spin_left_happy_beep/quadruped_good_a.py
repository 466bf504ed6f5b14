def k_chatty_full_spin_left_happy_beep():
    """One full turn left, then the happy sound."""
    rotate(angle=2 * math.pi)
    play_sound(sound="happy")
    wait(seconds=1.0)
