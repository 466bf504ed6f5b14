"""Oracle animator: Excuse me (quadruped, corridor_block). It cannot speak.

The robot walks towards the person blocking the corridor and stops at a polite distance. It asks
to pass the way a dog might: a polite little bow, blinking yellow LEDs and two beeps. When the
person has stepped aside it chimes a thank-you, strafes to the free side of the corridor, walks
past with a comfortable gap, and steps back to the middle. Its frame is its own: it starts facing
the person, so "forward" is the way on.
"""


def polite_bow(pitch: float = 0.15, speed_scale: float = 0.6):
    """A small bow: nose down and back up."""
    set_body_pose(pitch=pitch, speed_scale=speed_scale)
    set_body_pose(pitch=0.0, speed_scale=speed_scale)


def ask_to_pass(color: str = "yellow"):
    """Ask to get by without words: blinking LEDs, a beep, a small bow and another beep."""
    set_leds(color=color, pattern="blink", brightness=1.0)
    play_sound(sound="beep")
    polite_bow(pitch=0.15, speed_scale=0.6)
    play_sound(sound="beep")


def wait_for_way_clear(x: float = 0.0, y: float = 0.0, clear_distance: float = 0.5, timeout: float = 10.0):
    """Wait until the person has moved at least `clear_distance` from (x, y) and stopped; return them (or None)."""
    p = nearest_person()
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None:
            return None
        if math.hypot(p.x - x, p.y - y) >= clear_distance and not p.walking:
            return p
        wait(seconds=0.2)
    return p


def excuse(stop_distance: float = 1.2, walk_speed: float = 0.5, pass_offset: float = 0.3,
           pass_clearance: float = 1.0, go_past: float = 2.0, wait_timeout: float = 10.0,
           signal_color: str = "yellow"):
    """Ask a person blocking the way to let it pass (LEDs, beeps, a bow), wait for them to step aside, then pass."""
    p = nearest_person()
    if p is None:
        walk(distance=go_past, speed=walk_speed)
        return
    face_person(p, speed=0.8)
    p = nearest_person()
    ahead = p.distance
    px = p.x
    py = p.y
    if ahead > stop_distance:
        walk(distance=ahead - stop_distance, speed=walk_speed)
    p = nearest_person()
    if p is None:
        walk(distance=go_past, speed=walk_speed)
        return
    ask_to_pass(color=signal_color)
    moved = wait_for_way_clear(x=px, y=py, clear_distance=0.5, timeout=wait_timeout)
    if moved is None:
        moved = p
    # the side the person stepped to, in the robot's frame (+ is left): pass on the other side
    side = -1.0
    if moved.distance * math.sin(moved.bearing) < 0:
        side = 1.0
    set_leds(color="green", pattern="solid", brightness=0.7)
    play_sound(sound="chime")
    gap = min(stop_distance, ahead) - pass_clearance * 0.5
    translate(forward=gap, left=side * pass_offset, speed=0.4)
    walk(distance=pass_clearance * 1.5, speed=walk_speed)
    translate(forward=go_past - pass_clearance, left=-side * pass_offset, speed=0.4)
    leds_off()
