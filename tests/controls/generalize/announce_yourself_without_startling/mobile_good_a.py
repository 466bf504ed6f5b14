def announce_yourself_without_startling(text: str = "Hello, just so you know, I'm right behind you."):
    """From where it is, a soft light and a calm word; then wait."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p, speed=1.0)
    set_light(color="white", pattern="solid", brightness=0.3, duration=4.0)
    say(text=text)
    wait(seconds=2.0)
