def u_marathon_runner_goes_past():
    """When the runner comes close, looks at them and shouts encouragement."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.5)
    say(text="Go, go, go! You're doing brilliantly!")
