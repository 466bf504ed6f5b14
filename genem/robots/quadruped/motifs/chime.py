def chime(times: int = 1, gap_s: float = 0.9):
    """Chime: a pleasant bell tone, to announce, notify or mark something done.

    times: 1..5
    gap_s: 0.8..3.0 s
    """
    for i in range(times):
        play_sound(sound="chime")
        wait(seconds=gap_s)
