def watch_until_question(timeout: float = 25.0):
    """Keep the head on the person until they have asked their question and stopped talking; return them."""
    p = None
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return None
        look_at_person(person=p, speed=2.0)
        if "?" in p.last_said and not p.speaking:
            return p
        wait(seconds=0.1)
    return p


def d_teach_answer_without_voice():
    """Turn the base to the trainer, watch them, and answer with a happy sound and a green glow."""
    p = wait_for_person(max_distance=2.5, timeout=15.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    p = watch_until_question(timeout=25.0)
    if p is None:
        return
    play_sound(sound="happy")
    set_light(color="green", pattern="solid", brightness=0.5, duration=2.0)
    wait(seconds=2.0)
