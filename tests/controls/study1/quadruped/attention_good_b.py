"""Control (correct): faces the speaker with soft blue LEDs, nose slightly up, and nods in the pauses between
their lines and once they have finished."""


def attention(pitch: float = 0.18, glow: float = 0.3, end_quiet: float = 1.0):
    """Face the speaker, nod whenever they pause, and stop once they have been quiet for `end_quiet` s."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.8)
    set_body_pose(pitch=-0.06, speed_scale=0.4)
    set_leds(color="blue", pattern="solid", brightness=glow)
    was_speaking = False
    quiet = 0.0
    for i in range(150):
        p = nearest_person()
        if p is None:
            break
        if p.speaking:
            was_speaking = True
            quiet = 0.0
        else:
            if was_speaking:
                set_body_pose(pitch=pitch, speed_scale=0.7)
                set_body_pose(pitch=-0.06, speed_scale=0.7)
                was_speaking = False
            quiet = quiet + 0.1
            if quiet >= end_quiet and i > 30:
                break
        wait(seconds=0.1)
    leds_off()
    stand(speed_scale=0.4)
