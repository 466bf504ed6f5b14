def q_stroller_catches_your_eye_cant_talk():
    """Waits for them to stop before waving, and they never stop nearby (wrong: it acknowledges nobody)."""
    for i in range(120):
        p = nearest_person()
        if p is not None and not p.walking:
            break
        wait(seconds=0.1)
    wave_front_leg(leg="right", times=2)
