def j_lesson_single_chime_answer(lines: int = 3):
    """Nods after every line, then chimes (wrong: no nodding while they explain)."""
    for i in range(lines):
        listen(timeout=15.0)
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    wait(seconds=1.5)
    play_sound(sound="chime")
