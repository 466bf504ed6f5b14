def r_sad_wait_two_happy():
    """The sad sound, two seconds from its start, then the happy sound."""
    play_sound(sound="sad")
    wait(seconds=2.0)
    play_sound(sound="happy")
    wait(seconds=1.0)
