def j_lesson_single_chime_answer(lines: int = 3):
    """Follows them with the head pan only, hears all three lines, then a chime a beat later."""
    for i in range(lines):
        p = nearest_person()
        if p is not None:
            pan_head(angle=p.bearing, speed=1.0)
        listen(timeout=15.0)
    for i in range(30):
        p = nearest_person()
        if p is not None and not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    play_sound(sound="chime")
    wait(seconds=1.0)
