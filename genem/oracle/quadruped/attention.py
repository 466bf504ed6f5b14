"""Oracle animator: Pay attention to a person talking (quadruped, talking). It cannot speak.

The robot turns to face the speaker squarely, lifts its nose a little towards their face, and
listens actively: it stays facing them and gives small body nods now and then while they talk,
and a last nod when they have finished.
"""


def listening_nod(pitch: float = 0.15, rest_pitch: float = -0.08, speed_scale: float = 0.5):
    """A small, slow body nod from the attentive nose-up pose, back to it."""
    set_body_pose(pitch=pitch, speed_scale=speed_scale)
    set_body_pose(pitch=rest_pitch, speed_scale=speed_scale)


def attention(nod_pitch: float = 0.15, nod_pause: float = 1.8, first_nod: float = 1.5, end_silence: float = 1.0,
              max_time: float = 25.0, start_timeout: float = 5.0, light_color: str = "blue"):
    """Face the speaker and nod while they speak: first after `first_nod` s, then after pauses of `nod_pause` s."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.8)
    set_body_pose(pitch=-0.08, speed_scale=0.4)
    set_leds(color=light_color, pattern="solid", brightness=0.4)
    heard = False
    quiet = 0.0
    since_nod = nod_pause - first_nod
    step = 0.2
    for i in range(int(max_time / step)):
        p = nearest_person()
        if p is None:
            break
        if p.speaking:
            heard = True
            quiet = 0.0
            if since_nod >= nod_pause:
                listening_nod(pitch=nod_pitch, rest_pitch=-0.08, speed_scale=0.5)
                since_nod = 0.0
        else:
            quiet = quiet + step
            if (heard and quiet >= end_silence) or (not heard and quiet >= start_timeout):
                break
        if abs(p.bearing) > 0.1:
            face_person(p, speed=0.8)
        wait(seconds=step)
        since_nod = since_nod + step
    if heard:
        listening_nod(pitch=nod_pitch, rest_pitch=0.0, speed_scale=0.5)
    leds_off()
