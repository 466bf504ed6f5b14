def r_sad_wait_two_happy():
    """Plays the happy sound as soon as the sad one is over (wrong: no two-second wait)."""
    play_sound(sound="sad")
    wait(seconds=1.2)
    play_sound(sound="happy")
    wait(seconds=1.0)
