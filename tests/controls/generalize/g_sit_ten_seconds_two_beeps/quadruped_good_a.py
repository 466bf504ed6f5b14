def g_sit_ten_seconds_two_beeps():
    """Sit, ten seconds, stand, two beeps."""
    sit()
    wait(seconds=10.0)
    stand()
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
