"""Oracle animator: Acknowledge a person stopping by (quadruped, stop_by). It cannot speak.

The robot turns to keep the approaching person in view; once they have stopped in front of it,
it faces them squarely, lifts its nose a little (eye contact), nods, and greets them with a happy
sound, warm LEDs and a wave of its front leg. It keeps facing them while they stay, and watches
them leave before relaxing.
"""


def body_nod(pitch: float = 0.25, rest_pitch: float = -0.08, speed_scale: float = 0.7):
    """Nod with the body from an attentive, nose-up pose and come back to it."""
    set_body_pose(pitch=pitch, speed_scale=speed_scale)
    set_body_pose(pitch=rest_pitch, speed_scale=speed_scale)


def keep_facing(timeout: float = 8.0, arrive_distance: float = 2.5):
    """Turn to face the person as they come closer, until they stand still within `arrive_distance`."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return None
        if abs(p.bearing) > 0.05:
            face_person(p, speed=1.0)
        if not p.walking and p.distance <= arrive_distance:
            return p
        wait(seconds=0.1)
    return None


def acknowledge_stop(notice_distance: float = 6.0, arrive_distance: float = 2.5, nod_pitch: float = 0.25,
                     wave_times: int = 2, stay_timeout: float = 12.0, light_color: str = "cyan"):
    """Face a person who stops by, nod and greet them with a sound, LEDs and a leg wave; watch them leave."""
    p = wait_for_person(max_distance=notice_distance, timeout=10.0)
    if p is None:
        return
    p = keep_facing(timeout=10.0, arrive_distance=arrive_distance)
    if p is None:
        return
    face_person(p, speed=1.0)
    set_body_pose(pitch=-0.08, speed_scale=0.5)
    body_nod(pitch=nod_pitch, rest_pitch=-0.08, speed_scale=0.7)
    set_leds(color=light_color, pattern="solid", brightness=0.8)
    play_sound(sound="happy")
    wave_front_leg(leg="right", times=wave_times)
    for i in range(int(stay_timeout / 0.2)):
        p = nearest_person()
        if p is None or p.walking:
            break
        if abs(p.bearing) > 0.05:
            face_person(p, speed=0.8)
        wait(seconds=0.2)
    for i in range(15):
        p = nearest_person()
        if p is None or p.distance > 3.5:
            break
        if abs(p.bearing) > 0.05:
            face_person(p, speed=1.0)
        wait(seconds=0.1)
    leds_off()
    stand(speed_scale=0.5)
