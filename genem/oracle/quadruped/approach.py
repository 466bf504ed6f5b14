"""Oracle animator: Approach a person who says "Come here." (quadruped, come_here). It cannot speak.

The robot listens; when called it turns to the person, nods with its body and blinks its LEDs to
show it understood, walks over, and stops at a polite distance facing them, nose a little up.
"""


def body_nod(pitch: float = 0.25, speed_scale: float = 0.7):
    """Nod with the body: nose down and back level."""
    set_body_pose(pitch=pitch, speed_scale=speed_scale)
    set_body_pose(pitch=0.0, speed_scale=speed_scale)


def approach(polite_distance: float = 1.0, speed: float = 0.5, nod_pitch: float = 0.25,
             listen_timeout: float = 8.0, approach_timeout: float = 15.0, light_color: str = "blue"):
    """When called, nod and blink, walk to the person and stop at `polite_distance` facing them."""
    heard = listen(timeout=listen_timeout)
    p = nearest_person()
    if p is None:
        return
    if heard == "":
        face_person(p, speed=0.8)  # nobody called: notice the person, but do not walk up uninvited
        return
    face_person(p, speed=0.8)
    set_leds(color=light_color, pattern="blink", brightness=0.8, duration=1.5)
    body_nod(pitch=nod_pitch, speed_scale=0.7)
    navigate_to_person(p, distance=polite_distance, speed=speed, timeout=approach_timeout)
    p = nearest_person()
    if p is not None:
        face_person(p, speed=0.8)
    set_body_pose(pitch=-0.08, speed_scale=0.4)
    set_leds(color=light_color, pattern="solid", brightness=0.6, duration=1.0)
