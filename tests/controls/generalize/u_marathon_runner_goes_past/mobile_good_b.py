def wait_until_passed(timeout: float = 12.0):
    """Wait until the person has gone past (to the right) and is more than 3.2 m away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (p.bearing < 0 and p.distance > 3.2):
            return
        wait(seconds=0.1)

def u_marathon_runner_goes_past():
    """Follows the runner with its head, with a happy sound and a blinking yellow light as they pass."""
    p = wait_for_person(max_distance=3.4, timeout=10.0)
    if p is None:
        return
    play_sound(sound="happy")
    set_light(color="yellow", pattern="blink", duration=3.0)
    for i in range(15):
        q = nearest_person()
        if q is None:
            break
        look_at_person(person=q, speed=2.5)
        wait(seconds=0.1)
    wait_until_passed()
