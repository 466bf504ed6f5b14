def b_leave_after_chat(color: str = "cyan"):
    """Wait out each of the person's lines, then bow with a goodbye glow and back off."""
    p = nearest_person()
    if p is None:
        return
    for i in range(3):
        heard = listen(timeout=6.0)
    for i in range(30):
        if not nearest_person().speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    set_leds(color=color, pattern="solid", duration=2.0)
    set_body_pose(pitch=0.3, speed_scale=0.6)
    stand(speed_scale=0.6)
    walk(distance=-1.5, speed=0.4)
