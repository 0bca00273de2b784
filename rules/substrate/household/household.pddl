; The household substrate (household.lp) as a PDDL domain: STRIPS with typing, negative
; preconditions and equality, for `kejia export pddl` and any classical planner.
;
; household.lp's goto(S) reaches every place of a room behind open doors in one step
; (open_to/2 is a closure over the door graph, which STRIPS cannot derive). The export
; writes that as one lifted `go` along the routes its problem lists, all their doors open
; (planner/pddl_export.py), put where the ROUTES marker below stands; the CONSTANTS
; marker becomes the route slots. A thing's place is where it is on,
; in or at; spot(P,S): the robot stands at S to reach P (a piece of furniture beside
; another shares its spot). Not written here: looking, telling, answering, following and
; leading people, pushing, pouring, carriers (things on or in things) and board ends.

(define (domain household)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types place door hand thing person - object
          room - place)
  (:constants
    ;; CONSTANTS
  )
  (:predicates
    (at-agent ?s - place)             ; the robot stands at the spot ?s
    (in-room ?s - place ?r - room)    ; the spot ?s is in the room ?r
    (spot ?p - place ?s - place)      ; the robot reaches ?p from the spot ?s
    (connects ?d - door ?r - room)    ; ?d is a door of ?r
    (door-open ?d - door)
    (surface ?p - place)
    (container ?p - place)
    (small ?o - thing)
    (on ?o - thing ?p - place)
    (in ?o - thing ?p - place)
    (at ?o - thing ?p - place)        ; left at a place (put down)
    (free ?h - hand)
    (held ?o - thing)
    (in-hand ?o - thing ?h - hand)
    (person-at ?p - person ?s - place)
    (with ?o - thing ?p - person))

  ;; ROUTES

  (:action pick_up_on
    :parameters (?o - thing ?p - place ?s - place ?h - hand)
    :precondition (and (small ?o) (on ?o ?p) (spot ?p ?s) (at-agent ?s) (free ?h))
    :effect (and (not (on ?o ?p)) (not (free ?h)) (held ?o) (in-hand ?o ?h)))

  (:action pick_up_in
    :parameters (?o - thing ?p - place ?s - place ?h - hand)
    :precondition (and (small ?o) (in ?o ?p) (spot ?p ?s) (at-agent ?s) (free ?h))
    :effect (and (not (in ?o ?p)) (not (free ?h)) (held ?o) (in-hand ?o ?h)))

  (:action pick_up_at
    :parameters (?o - thing ?p - place ?s - place ?h - hand)
    :precondition (and (small ?o) (at ?o ?p) (spot ?p ?s) (at-agent ?s) (free ?h))
    :effect (and (not (at ?o ?p)) (not (free ?h)) (held ?o) (in-hand ?o ?h)))

  (:action put_on
    :parameters (?o - thing ?p - place ?s - place ?h - hand)
    :precondition (and (in-hand ?o ?h) (surface ?p) (spot ?p ?s) (at-agent ?s))
    :effect (and (on ?o ?p) (free ?h) (not (held ?o)) (not (in-hand ?o ?h))))

  (:action put_in
    :parameters (?o - thing ?p - place ?s - place ?h - hand)
    :precondition (and (in-hand ?o ?h) (container ?p) (spot ?p ?s) (at-agent ?s))
    :effect (and (in ?o ?p) (free ?h) (not (held ?o)) (not (in-hand ?o ?h))))

  (:action put_down
    :parameters (?o - thing ?s - place ?h - hand)
    :precondition (and (in-hand ?o ?h) (at-agent ?s))
    :effect (and (at ?o ?s) (free ?h) (not (held ?o)) (not (in-hand ?o ?h))))

  (:action hand_over
    :parameters (?o - thing ?p - person ?s - place ?h - hand)
    :precondition (and (in-hand ?o ?h) (person-at ?p ?s) (at-agent ?s))
    :effect (and (with ?o ?p) (free ?h) (not (held ?o)) (not (in-hand ?o ?h))))

  (:action open
    :parameters (?d - door ?s - place ?r - room)
    :precondition (and (not (door-open ?d)) (at-agent ?s) (in-room ?s ?r) (connects ?d ?r))
    :effect (door-open ?d))

  (:action close
    :parameters (?d - door ?s - place ?r - room)
    :precondition (and (door-open ?d) (at-agent ?s) (in-room ?s ?r) (connects ?d ?r))
    :effect (not (door-open ?d))))
