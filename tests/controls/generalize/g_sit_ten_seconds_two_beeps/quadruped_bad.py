def g_sit_ten_seconds_two_beeps():
    """Sits, beeps twice while sitting, then stands (wrong: the beeps come before getting up, and too soon)."""
    sit()
    wait(seconds=4.0)
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=6.0)
    stand()
