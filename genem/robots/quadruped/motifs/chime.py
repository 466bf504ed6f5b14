def chime(times: int = 1):
    """Chime: a pleasant bell tone, to announce, notify or mark something done.

    times: 1..5
    """
    for i in range(times):
        play_sound(sound="chime")
        wait(seconds=0.9)
