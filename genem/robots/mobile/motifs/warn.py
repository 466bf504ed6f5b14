def warn(times: int = 3):
    """Warn: signal danger or a problem (red flashes with alert sounds).

    times: 1..10
    """
    for i in range(times):
        play_sound(sound="alert")
        set_light(color="red", pattern="solid", brightness=1.0, duration=0.4)
        wait(seconds=0.7)
