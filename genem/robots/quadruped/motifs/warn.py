def warn(color: str = "red", times: int = 3):
    """Warn: an alarm for danger or a problem: flashes of light, each with an alert sound.

    color: colour
    times: 1..10
    """
    for i in range(times):
        set_leds(color=color, brightness=1.0, duration=0.4)
        play_sound(sound="alert")
        wait(seconds=0.8)
