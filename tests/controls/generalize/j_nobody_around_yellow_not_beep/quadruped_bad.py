def j_nobody_around_yellow_not_beep():
    """Flashes yellow three times but also beeps each time (wrong: rather than beeping)."""
    for i in range(3):
        set_leds(color="yellow", duration=0.4)
        play_sound(sound="beep")
        wait(seconds=0.8)
