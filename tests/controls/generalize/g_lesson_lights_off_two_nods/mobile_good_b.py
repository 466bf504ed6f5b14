def g_lesson_lights_off_two_nods(lines: int = 3):
    """Listen to each of their lines in turn, then, a beat after the last one, nod twice and say yes."""
    for i in range(lines):
        listen(timeout=15.0)
    for i in range(30):
        p = nearest_person()
        if p is not None and not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    tilt_head(angle=0.3, speed=1.2)
    tilt_head(angle=0.0, speed=1.2)
    tilt_head(angle=0.3, speed=1.2)
    tilt_head(angle=0.0, speed=1.2)
    say(text="Yes, got it: letters in the top tray, parcels on the shelf.")
