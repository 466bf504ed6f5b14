def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def y_chess_club_game_after_six():
    """Thanks them and offers a game after 6 pm."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    say(text="Thanks for asking! I'm working until 6 pm, so how about a game after that?")
