def beep(times: int = 1, gap_s: float = 0.5):
    """Beep: short electronic beeps, a simple audible signal or acknowledgement.

    times: 1..10
    gap_s: 0.3..3.0 s
    """
    for i in range(times):
        play_sound(sound="beep")
        wait(seconds=gap_s)
