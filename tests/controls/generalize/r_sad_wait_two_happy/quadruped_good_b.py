def r_sad_wait_two_happy():
    """Lets the sad sound finish (1.2 s), waits two more seconds, then plays the happy sound."""
    play_sound(sound="sad")
    wait(seconds=1.2)
    wait(seconds=2.0)
    play_sound(sound="happy")
    wait(seconds=1.0)
