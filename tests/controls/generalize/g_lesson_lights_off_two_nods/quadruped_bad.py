def g_lesson_lights_off_two_nods():
    """Two nods at the question, but with a green 'yes' glow (wrong: the lights were to stay off)."""
    for i in range(300):
        p = nearest_person()
        if p is not None and "?" in p.last_said and not p.speaking:
            break
        wait(seconds=0.1)
    set_leds(color="green", duration=2.0)
    for i in range(2):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
