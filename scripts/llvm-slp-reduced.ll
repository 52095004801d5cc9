; A reduced reproduction of an LLVM SLP-vectorizer fault: the input verifies; after
;   opt -passes=slp-vectorizer,verify -disable-output llvm-slp-reduced.ll
; the verifier reports "Instruction does not dominate all uses!" (a vector xor used by an and placed
; before it). Reduced automatically (instructions replaced by poison, branches made constant, each
; step kept only while the fault remained) from lanes::avx512::trace of commit c88144e built for
; x86-64-v4 (scripts/llvm_slp_repro.sh). Broken with target-cpu x86-64-v3, x86-64-v4 or znver5; not
; with x86-64 or x86-64-v2 (LLVM 22.1.2 of rustc 1.95.0).
target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-i128:128-f80:128-n8:16:32:64-S128"
target triple = "x86_64-unknown-linux-gnu"

define void @trace(ptr %6) #0 personality ptr @rust_eh_personality {
  %8 = getelementptr inbounds nuw i8, ptr poison, i64 240
  %9 = getelementptr inbounds nuw i8, ptr poison, i64 24
  %10 = getelementptr inbounds nuw i8, ptr poison, i64 32
  %11 = getelementptr inbounds nuw i8, ptr poison, i64 40
  %12 = getelementptr inbounds nuw i8, ptr poison, i64 48
  br i1 poison, label %21, label %14

13:                                               ; preds = %56, %13
  br label %13

14:                                               ; preds = %27, %7
  %15 = phi i64 [ %36, %27 ], [ poison, %7 ]
  %16 = phi i64 [ %34, %27 ], [ poison, %7 ]
  %17 = phi i64 [ %32, %27 ], [ poison, %7 ]
  %18 = select i1 poison, i64 %17, i64 poison
  %19 = select i1 poison, i64 %16, i64 poison
  %20 = select i1 poison, i64 %15, i64 poison
  store i64 %18, ptr %9, align 8
  store i64 %19, ptr %10, align 32
  store i64 poison, ptr %11, align 8
  store i64 %20, ptr %12, align 16
  invoke fastcc void @hop(ptr poison, double poison, double poison, ptr poison, ptr %6) #3
          to label %55 unwind label %56

21:                                               ; preds = %37, %7
  %22 = phi i64 [ %54, %37 ], [ poison, %7 ]
  %23 = phi i64 [ %42, %37 ], [ 9218868437227405312, %7 ]
  %24 = phi i64 [ %46, %37 ], [ 9218868437227405312, %7 ]
  %25 = phi i64 [ %47, %37 ], [ 0, %7 ]
  %26 = phi i64 [ %51, %37 ], [ poison, %7 ]
  br i1 poison, label %37, label %27

27:                                               ; preds = %21
  %28 = and i64 poison, %23
  %29 = and i64 poison, %24
  %30 = and i64 %25, poison
  %31 = and i64 poison, %28
  %32 = or disjoint i64 poison, %31
  %33 = and i64 poison, %29
  %34 = or disjoint i64 poison, %33
  %35 = and i64 poison, %30
  %36 = or disjoint i64 poison, %35
  br label %14

37:                                               ; preds = %21
  %38 = select i1 poison, i64 poison, i64 0
  %39 = select i1 poison, i64 poison, i64 0
  %40 = xor i64 %38, -1
  %41 = and i64 %23, %40
  %42 = or disjoint i64 %41, poison
  %43 = and i64 poison, %26
  %44 = xor i64 poison, -1
  %45 = and i64 %24, %44
  %46 = or disjoint i64 %45, %43
  store i64 poison, ptr %8, align 16
  %47 = or i64 %39, %25
  %48 = or i64 poison, %22
  %49 = xor i64 %48, -1
  %50 = and i64 poison, %49
  %51 = or disjoint i64 %50, poison
  %52 = bitcast i64 %51 to double
  %53 = fcmp olt double poison, %52
  %54 = select i1 %53, i64 -1, i64 %48
  br label %21

55:                                               ; preds = %14
  unreachable

56:                                               ; preds = %14
  %57 = landingpad { ptr, i32 }
          cleanup
  br label %13
}

define internal fastcc void @hop(ptr %0, double %1, double %2, ptr %3, ptr %4) #1 personality ptr @rust_eh_personality {
  ret void
}

declare i32 @rust_eh_personality(i32, i32, i64, ptr, ptr) #2

attributes #0 = { uwtable "target-cpu"="x86-64-v4" }
attributes #1 = { inlinehint uwtable "target-cpu"="x86-64-v4" }
attributes #2 = { nounwind uwtable "target-cpu"="x86-64-v4" }
attributes #3 = { inlinehint }
