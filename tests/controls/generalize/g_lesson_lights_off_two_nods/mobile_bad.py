def g_lesson_lights_off_two_nods(lines: int = 3):
    """Nods twice after every line (wrong: it nods along during the lesson, not only at the question)."""
    for i in range(lines):
        listen(timeout=15.0)
        wait(seconds=0.5)
        for j in range(2):
            tilt_head(angle=0.3, speed=2.0)
            tilt_head(angle=0.0, speed=2.0)
