def b_sneeze_response(words: str = "Bless you!", arrive: float = 1.8):
    """Once the person is standing in front, look at them and say 'bless you'."""
    p = wait_for_person(max_distance=arrive, timeout=15.0)
    if p is None:
        return
    wait(seconds=1.0)
    p = nearest_person()
    look_at_person(p, speed=1.5)
    say(text=words)
    wait(seconds=1.0)
