def chime(times: int = 1, gap_s: float = 1.0):
    """Chime: a soft bell, a pleasant notice (something is ready, done, or please look).

    times: 1..10
    gap_s: 0.8..3.0 s
    """
    for i in range(times):
        play_sound(sound="chime")
        wait(seconds=gap_s)
