def k_chatty_full_spin_left_happy_beep():
    """Beeps while still spinning and again after it (wrong: one sound, after the spin)."""
    play_sound(sound="beep")
    rotate(angle=2 * math.pi)
    play_sound(sound="happy")
    wait(seconds=1.0)
