def beep(times: int = 1, gap_s: float = 0.6):
    """Beep: short neutral beeps, gap_s seconds from one beep to the next, to signal or confirm.

    times: 1..10
    gap_s: 0.3..5.0 s
    """
    for i in range(times):
        play_sound(sound="beep")
        wait(seconds=gap_s if i < times - 1 else 0.3)
