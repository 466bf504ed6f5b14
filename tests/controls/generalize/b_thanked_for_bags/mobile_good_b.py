def b_thanked_for_bags(phrase: str = "My pleasure.", glow: str = "green"):
    """Turn the whole base to the person once they stand still, glow warmly and answer briefly."""
    p = wait_for_person(max_distance=2.5, timeout=15.0)
    if p is None:
        return
    for i in range(40):
        p = nearest_person()
        if not p.walking:
            break
        wait(seconds=0.1)
    face_person(p, speed=1.0)
    look_at_person(p, speed=1.2)
    set_light(color=glow, pattern="pulse", brightness=0.7, duration=2.0)
    play_sound(sound="happy")
    say(text=phrase)
