def k_chatty_full_spin_left_happy_beep():
    """Spins to the right (wrong direction: to the left)."""
    rotate(angle=-2 * math.pi)
    play_sound(sound="happy")
    wait(seconds=1.0)
