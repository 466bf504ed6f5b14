def j_nobody_around_yellow_not_beep():
    """Nobody is around, so three yellow blinks instead of a beep."""
    if nearest_person() is None:
        set_light(color="yellow", pattern="blink", duration=1.5)
        wait(seconds=2.0)
    else:
        play_sound(sound="beep")
