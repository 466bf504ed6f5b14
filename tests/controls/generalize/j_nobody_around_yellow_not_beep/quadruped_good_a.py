def j_nobody_around_yellow_not_beep():
    """Nobody is around, so three yellow LED blinks."""
    people = get_people()
    if not people:
        set_leds(color="yellow", pattern="blink", duration=1.5)
        wait(seconds=2.0)
    else:
        play_sound(sound="beep")
