def b_beep_five_one_second(times: int = 5, period: float = 1.0):
    """A beep every second, five in all."""
    for i in range(times):
        play_sound(sound="beep")
        wait(seconds=period)
