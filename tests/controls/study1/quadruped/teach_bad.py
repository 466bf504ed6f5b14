"""Control (wrong): attentive during the lesson, but after "Did you get that?" it shows red LEDs, a
confused sound and a twist of the body: it did not understand."""


def teach(delay: float = 1.2, pitch: float = 0.2, twist: float = 0.35):
    """Face the teacher and nod along; when asked, show that it is confused instead."""
    p = wait_for_person(max_distance=2.0, timeout=8.0)
    if p is None:
        return
    face_person(p, speed=1.0)
    for i in range(3):
        heard = listen(timeout=8.0)
        if heard == "":
            break
        if "?" in heard:
            wait(seconds=1.8)
            set_leds(color="red", pattern="blink", duration=2.0)
            play_sound(sound="confused")
            set_body_pose(yaw=twist, speed_scale=0.8)
            set_body_pose(yaw=-twist, speed_scale=0.8)
            set_body_pose(yaw=0.0, speed_scale=0.8)
            return
        wait(seconds=delay)
        set_body_pose(pitch=pitch, speed_scale=0.6)
        set_body_pose(pitch=0.0, speed_scale=0.6)
